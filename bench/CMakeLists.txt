# bench: the benchmark program (issue 3); filled in later.
