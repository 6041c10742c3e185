# Tests for experiments/: the Rescue-SPATAP simulator, district sampling, the experiments.
rcrs_add_test(experiments_tests
  SOURCES
    csv_table_test.cpp
    district_sampler_test.cpp
    episode_test.cpp
    experiments_test.cpp
    parallel_runner_test.cpp
  LINKS rcrs::experiments)
