#pragma once
// The scenario file's parameter sections (navigation, manipulation, success_checks, servo,
// depth_noise, perception, monitor): each is a *Params struct whose every field can be set by
// its own name, range-checked by the struct's own validation, errors at the key's line.

#include <string>
#include <variant>

#include "faultline/isolation/strict_yaml.h"

namespace faultline::testbed::internal {

template <typename P>
struct ParamField {
  const char* key;
  std::variant<double P::*, int P::*, bool P::*> member;
};

// Reads the optional section `key` of `r` into `params`: every key must be a field of
// `fields`; then `validate(params)` (which throws std::invalid_argument naming the field) is
// turned into an error at that field's line, or at the section's when it names none.
template <typename P, std::size_t N, typename Validate>
void ReadParamsSection(yaml::MapReader& r, const std::string& key, const ParamField<P> (&fields)[N],
                       Validate validate, P* params) {
  if (!r.Has(key)) {
    r.OptionalNode(key);
    return;
  }
  yaml::MapReader section = r.Map(key);
  for (const ParamField<P>& f : fields) {
    if (const auto* d = std::get_if<double P::*>(&f.member)) {
      params->*(*d) = section.Double(f.key, params->*(*d));
    } else if (const auto* i = std::get_if<int P::*>(&f.member)) {
      params->*(*i) = section.Int(f.key, params->*(*i));
    } else {
      const auto b = std::get<bool P::*>(f.member);
      params->*b = section.Bool(f.key, params->*b);
    }
  }
  section.Finish();
  try {
    validate(*params);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const ParamField<P>& f : fields) {
      const std::string name = f.key;
      for (std::size_t at = what.find(name); at != std::string::npos; at = what.find(name, at + 1)) {
        const bool starts = at == 0 || !(std::isalnum(static_cast<unsigned char>(what[at - 1])) || what[at - 1] == '_');
        const std::size_t end = at + name.size();
        const bool ends = end == what.size() || !(std::isalnum(static_cast<unsigned char>(what[end])) || what[end] == '_');
        if (starts && ends && section.Has(name)) section.Fail(name, what);
      }
    }
    r.Fail(key, what);
  }
}

}  // namespace faultline::testbed::internal
