# Project-wide compile options, applied through an interface target so each library opts in explicitly.
add_library(rcrs_compile_options INTERFACE)
add_library(rcrs::compile_options ALIAS rcrs_compile_options)
target_compile_options(rcrs_compile_options INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)

if(RCRS_ENABLE_SANITIZERS)
  set(_rcrs_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_compile_options(rcrs_compile_options INTERFACE ${_rcrs_san})
  target_link_options(rcrs_compile_options INTERFACE ${_rcrs_san})
endif()

# rcrs_add_library(<name> SOURCES ... PUBLIC_LINKS ... PRIVATE_LINKS ...): one library per folder, with the
# namespaced alias rcrs::<name> and the repository root as its (rooted) include directory.
function(rcrs_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINKS;PRIVATE_LINKS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  add_library(rcrs::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LINKS} PRIVATE rcrs::compile_options ${ARG_PRIVATE_LINKS})
endfunction()
