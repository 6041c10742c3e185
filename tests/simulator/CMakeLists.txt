# Tests for simulator/. One executable per part; add new ones below (the mini kernel's tests have their own).

# ---- Rescue-SPATAP simulator, district sampling, experiments (issue 4) ----------------------------------------
rcrs_add_test(simulator_tests
  SOURCES
    csv_table_test.cpp
    district_sampler_test.cpp
    episode_test.cpp
    experiments_test.cpp
    parallel_runner_test.cpp
  LINKS rcrs::simulator)

# ---- mini kernel (issue 5) ---------------------------------------------------------------------------------------
