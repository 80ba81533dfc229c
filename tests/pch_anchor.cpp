// The one source of erl2d_tests_pch, the target that owns the test binary's precompiled Catch2
// header (tests/CMakeLists.txt); erl2d_tests reuses it. The program itself does nothing.
int main() { return 0; }
