include(doctest)

# A ';' in a test case's name makes doctest_discover_tests register two CTest tests that each
# select no test case, and so pass without running anything: refuse it at configure time.
file(GLOB _impulse_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
foreach(_file ${_impulse_test_sources})
  file(STRINGS ${_file} _split REGEX "TEST_CASE\\(\"[^\"]*;")
  if(_split)
    message(FATAL_ERROR "${_file}: a TEST_CASE name contains ';', which CTest splits into tests that run nothing")
  endif()
endforeach()

add_executable(physics_tests
  main.cpp
  test_seed_exercises.cpp
  test_closed_forms.cpp
  test_restitution_rule.cpp
  test_collide.cpp
  test_polygons.cpp
  test_time_of_impact.cpp
  test_events.cpp
  test_friction.cpp
  test_sustained_contact.cpp
  test_random_scenes.cpp
  test_stepped.cpp
  test_contact_solver_wide.cpp
  test_contact_recycling.cpp
  test_joints_exact.cpp
  test_stepped_joints.cpp
  test_hinged_chain.cpp
  test_bench.cpp
  test_world_polygon_same_bits.cpp)
target_link_libraries(physics_tests PRIVATE impulse_physics impulse_scenes doctest::doctest)
doctest_discover_tests(physics_tests)

add_executable(lesson_tests
  main.cpp
  test_lessons.cpp
  test_polygon_lessons.cpp
  test_explain.cpp
  test_explain_links.cpp
  test_authoring.cpp
  test_lessons_readme.cpp
  test_sheet.cpp
  test_hostile_input.cpp
  test_find.cpp
  test_textbook_lessons.cpp
  test_links_loader.cpp)
target_link_libraries(lesson_tests PRIVATE impulse_explain doctest::doctest)
target_compile_definitions(lesson_tests PRIVATE IMPULSE_LESSONS_DIR="${PROJECT_SOURCE_DIR}/lessons"
  IMPULSE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
doctest_discover_tests(lesson_tests)

# The command line, run as a user runs it: messages and exit codes.
add_executable(cli_tests main.cpp test_cli.cpp test_cli_teaching.cpp test_cli_find.cpp test_cli_quiz.cpp test_cli_keys.cpp
  test_cli_slips.cpp test_cli_export.cpp test_cli_sheets.cpp test_bench_cli.cpp)
target_link_libraries(cli_tests PRIVATE doctest::doctest nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE
  IMPULSE_EXE="$<TARGET_FILE:impulse>"
  IMPULSE_LESSONS_DIR="${PROJECT_SOURCE_DIR}/lessons"
  IMPULSE_BAD_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/bad"
  IMPULSE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(cli_tests impulse)
doctest_discover_tests(cli_tests)

# The renderer: real frames (small), checked for what they must show.
add_executable(render_tests main.cpp test_render.cpp test_render_joints.cpp test_chart.cpp test_render_range.cpp
  test_render_overlays.cpp test_vector.cpp test_labels.cpp)
pkg_check_modules(STB_TESTS REQUIRED IMPORTED_TARGET stb)
find_package(EXPAT REQUIRED)  # parses the SVG the tests check, independently of the writer
target_link_libraries(render_tests PRIVATE impulse_render doctest::doctest PkgConfig::STB_TESTS EXPAT::EXPAT)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(render_tests PRIVATE
  IMPULSE_EXE="$<TARGET_FILE:impulse>"
  IMPULSE_LESSONS_DIR="${PROJECT_SOURCE_DIR}/lessons")
add_dependencies(render_tests impulse)
doctest_discover_tests(render_tests)

# Box2D as the reference implementation (CTest label `reference`).
if(TARGET impulse_reference)
  add_executable(reference_tests main.cpp reference/test_reference.cpp)
  target_link_libraries(reference_tests PRIVATE impulse_reference doctest::doctest)
  target_compile_definitions(reference_tests PRIVATE IMPULSE_LESSONS_DIR="${PROJECT_SOURCE_DIR}/lessons"
                             IMPULSE_EXE="$<TARGET_FILE:impulse>")
  add_dependencies(reference_tests impulse)
  doctest_discover_tests(reference_tests PROPERTIES LABELS reference)
endif()

# The stability suite (CTest label `stability`): each extreme with its stated promise, checked
# against closed forms, and the measured figures printed as "FIGURE | ..." lines
# (scripts/stability-table.sh turns them into the README's table).
add_executable(stability_tests main.cpp test_stability.cpp test_determinism.cpp test_non_finite.cpp
  test_stability_stepped.cpp)
target_link_libraries(stability_tests PRIVATE impulse_lesson impulse_scenes doctest::doctest)
target_compile_definitions(stability_tests PRIVATE
  IMPULSE_EXE="$<TARGET_FILE:impulse>"
  IMPULSE_LESSONS_DIR="${PROJECT_SOURCE_DIR}/lessons")
add_dependencies(stability_tests impulse)
doctest_discover_tests(stability_tests PROPERTIES LABELS stability)

# The exported course pages in headless Chromium (CTest label `browser`): the page's script run
# for real, its positions checked against stateAt, the quiz and the steps driven as a student
# would. Exits 77 (skipped) with a message when Chromium is not installed.
add_executable(browser_tests test_browser.cpp)
target_link_libraries(browser_tests PRIVATE impulse_render doctest::doctest nlohmann_json::nlohmann_json)
target_include_directories(browser_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(browser_tests PRIVATE
  IMPULSE_EXE="$<TARGET_FILE:impulse>"
  IMPULSE_LESSONS_DIR="${PROJECT_SOURCE_DIR}/lessons"
  IMPULSE_BROWSER_OUT="${CMAKE_BINARY_DIR}/browser")
add_dependencies(browser_tests impulse)
foreach(_lesson 7.1 7.2)
  add_test(NAME "browser: the exported page of ${_lesson}"
           COMMAND browser_tests "--test-case=the exported page of ${_lesson} in Chromium")
  set_tests_properties("browser: the exported page of ${_lesson}" PROPERTIES
    LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
add_test(NAME "browser: console errors are seen" COMMAND browser_tests "--test-case=the browser session catches*")
set_tests_properties("browser: console errors are seen" PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 120)

# The installed tree, run from a folder outside the repository (CTest label `install`).
add_test(NAME "install: the installed impulse runs from anywhere"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties("install: the installed impulse runs from anywhere" PROPERTIES LABELS install TIMEOUT 300)

# scripts/bench-vs-v3.sh's goal table worked out from stand-ins that print known figures (the
# real comparison needs Box2D v3, which is outside the project). Exits 77 (skipped) without jq.
add_test(NAME "bench-vs-v3.sh: the goal table from known figures" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_vs_v3_test.sh)
set_tests_properties("bench-vs-v3.sh: the goal table from known figures" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)

# The wide contact solver's AVX2 code stays inside its kernels, so the program runs on a CPU
# without AVX2 (where those kernels are never called). Exits 77 (skipped) without objdump.
add_test(NAME "avx2: AVX code only in the wide contact solver's kernels"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/avx2_confined_test.sh $<TARGET_FILE:impulse>)
set_tests_properties("avx2: AVX code only in the wide contact solver's kernels" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
