# common/: header-only, standard-library-only utilities that every library may use, the planner included
# (architecture.md allows it nothing but Eigen; these headers bring in no library). Today: the one set of
# configuration value parsers (value_parse.h).
add_library(rcrs_common INTERFACE)
add_library(rcrs::common ALIAS rcrs_common)
target_include_directories(rcrs_common INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
