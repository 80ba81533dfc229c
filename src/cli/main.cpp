// erl2d: the command-line entry point. The command line itself, and the mapping of errors to
// exit codes (0, 1, 2, 75), are cli/entry.cpp's, shared with the Python module.
#include "cli/entry.h"

int main(int argc, char** argv) { return erl2d::cli::main_entry(argc, argv); }
