#include "program.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

namespace faultline::testing {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int ProgramResult::exit_code() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

Process StartProgram(const std::string& exe, const std::vector<std::string>& args, const std::string& log_dir,
                     const std::string& tag, const std::map<std::string, std::string>& env) {
  Process p;
  p.out_path = log_dir + "/" + tag + ".stdout";
  p.err_path = log_dir + "/" + tag + ".stderr";
  p.pid = ::fork();
  if (p.pid == 0) {
    const int out = ::open(p.out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(p.err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return p;
}

ProgramResult WaitProgram(const Process& p) {
  ProgramResult r;
  while (::waitpid(p.pid, &r.status, 0) < 0 && errno == EINTR) {
  }
  r.out = ReadAll(p.out_path);
  r.err = ReadAll(p.err_path);
  return r;
}

}  // namespace faultline::testing
