# Benchmarks (Google Benchmark or bench binaries that print a table); never run by ctest.
