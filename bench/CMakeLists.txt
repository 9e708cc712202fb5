# Benchmarks live behind 'twbmr bench' (apps/bench_command.cc).
