#include "commands.h"

int main(int argc, char** argv) { return faultline::cli::RunMain(argc, argv); }
