# experiment binaries: one small main() each
