#include <cstdio>
int main() { std::puts("edmc: under construction"); return 0; }
