# Tests for replay/: the log readers, the page data, the command line, and the page in a real browser.
find_package(LibArchive REQUIRED)

if(RCRS_BUILD_TESTS)
  rcrs_add_test(replay_test
    SOURCES
      kernel_log_reader_test.cpp
      mini_record_reader_test.cpp
      page_writer_test.cpp
      truth_tracker_test.cpp
      replay_cli_test.cpp
    LINKS rcrs::replay LibArchive::LibArchive nlohmann_json::nlohmann_json)
  target_compile_definitions(replay_test PRIVATE
    RCRS_REPLAY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    RCRS_REPLAY_EXE="$<TARGET_FILE:rcrs-replay>"
    RCRS_MINI_KERNEL_EXE="$<TARGET_FILE:rcrs-mini-kernel>")
  add_dependencies(replay_test rcrs-replay rcrs-mini-kernel)

  # The page of a recorded real-kernel game in headless Chromium (Node + puppeteer-core from
  # tests/replay/browser/package.json); exits 77 (skipped) without node, the module or chromium.
  add_test(NAME replay_browser_test
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run_browser_test.sh $<TARGET_FILE:rcrs-replay>
            ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(replay_browser_test PROPERTIES SKIP_RETURN_CODE 77 LABELS browser TIMEOUT 120)
endif()
