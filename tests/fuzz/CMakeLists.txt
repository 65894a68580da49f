# The lesson-loader fuzzer (libFuzzer, clang only): cmake -DIMPULSE_FUZZ=ON with
# CMAKE_CXX_COMPILER=clang++ (the top CMakeLists.txt instruments the whole build);
# scripts/fuzz.sh does both and runs it.
#
# toml++ is compiled into the target header-only (not Debian's shared library), so the parser
# itself is instrumented: the fuzzer then sees, and steers by, toml++'s own branches.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IMPULSE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(fuzz_lesson fuzz_lesson.cpp ${IMPULSE_LESSON_SOURCES})
target_include_directories(fuzz_lesson PRIVATE ${PROJECT_SOURCE_DIR}/src
  $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(fuzz_lesson PRIVATE TOML_HEADER_ONLY=1
  IMPULSE_SOURCE_LESSONS_DIR="${PROJECT_SOURCE_DIR}/lessons")
target_link_libraries(fuzz_lesson PRIVATE impulse_physics)
target_link_options(fuzz_lesson PRIVATE -fsanitize=fuzzer)
