#include "commands.h"

int main(int argc, char** argv) { return faultline::tools::RunMain(argc, argv); }
