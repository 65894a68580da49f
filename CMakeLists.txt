cmake_minimum_required(VERSION 3.25)
project(impulse VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: the solver is meant to be run, not stepped through.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra)
# Same input, same bits: no fused multiply-add contraction or fast-math reassociation.
add_compile_options(-ffp-contract=off)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(doctest 2 REQUIRED)

# physics: the solver. Knows nothing of files, TOML, OpenGL or the terminal.
add_library(impulse_physics STATIC
  src/physics/shape.cpp
  src/physics/body.cpp
  src/physics/motion.cpp
  src/physics/collide.cpp
  src/physics/restitution_impulse.cpp
  src/physics/friction_impulse.cpp
  src/physics/collision_response.cpp
  src/physics/audit.cpp
  src/physics/local_frame.cpp
  src/physics/time_of_impact.cpp
  src/physics/pivot_contact.cpp
  src/physics/world.cpp)
target_include_directories(impulse_physics PUBLIC src)
target_link_libraries(impulse_physics PUBLIC Eigen3::Eigen)

# lesson: lesson files (TOML) to a physics scene, with errors that name file, line and key.
add_library(impulse_lesson STATIC
  src/lesson/lesson_error.cpp
  src/lesson/suggest.cpp
  src/lesson/lesson_loader.cpp
  src/lesson/bundled_lessons.cpp)
target_link_libraries(impulse_lesson PUBLIC impulse_physics tomlplusplus::tomlplusplus)
target_compile_definitions(impulse_lesson PRIVATE
  IMPULSE_SOURCE_LESSONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lessons")

# explain: the worked solution, formatted from the solver's trace (never recomputed).
add_library(impulse_explain STATIC
  src/explain/format.cpp
  src/explain/solution_steps.cpp
  src/explain/json_report.cpp)
target_link_libraries(impulse_explain PUBLIC impulse_lesson nlohmann_json::nlohmann_json)

add_executable(impulse
  src/cli/main.cpp
  src/cli/step_through.cpp)
target_link_libraries(impulse PRIVATE impulse_explain CLI11::CLI11)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
