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

# The lesson-loader fuzzer (tests/fuzz, clang's libFuzzer; scripts/fuzz.sh). Everything in a fuzz
# build is instrumented for coverage and checked by ASan and UBSan, so the fuzzer steers by the
# solver's branches too and any memory or undefined-behaviour error is a finding.
option(IMPULSE_FUZZ "Build the lesson-loader fuzzer fuzz_lesson (needs clang)" OFF)
if(IMPULSE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g
    -D_GLIBCXX_ASSERTIONS)  # libstdc++ checks too: an empty optional read, an index out of range
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(doctest 2 REQUIRED)

# physics: the solver. Knows nothing of files, TOML, OpenGL or the terminal.
add_library(impulse_physics STATIC
  src/physics/shape.cpp
  src/physics/mass_properties.cpp
  src/physics/polygon_check.cpp
  src/physics/body.cpp
  src/physics/motion.cpp
  src/physics/collide.cpp
  src/physics/world_polygon.cpp
  src/physics/restitution_impulse.cpp
  src/physics/restitution_rule.cpp
  src/physics/friction_impulse.cpp
  src/physics/collision_response.cpp
  src/physics/audit.cpp
  src/physics/local_frame.cpp
  src/physics/time_of_impact.cpp
  src/physics/corner_roll.cpp
  src/physics/pivot_contact.cpp
  src/physics/resting_contact.cpp
  src/physics/finite_state.cpp
  src/physics/state_hash.cpp
  src/physics/world.cpp
  src/physics/closest_approach.cpp
  src/physics/broad_phase.cpp
  src/physics/contact_solver.cpp
  src/physics/contact_colouring.cpp
  src/physics/contact_recycling.cpp
  src/physics/contact_solver_wide.cpp
  src/physics/stepped_world.cpp
  src/physics/soft_joint.cpp
  src/physics/soft_pin_joint.cpp
  src/physics/soft_weld_joint.cpp
  src/physics/soft_rope_joint.cpp
  src/physics/soft_joints.cpp
  src/physics/stepped_rope_jerk.cpp
  src/physics/rigid_group.cpp
  src/physics/exact_support.cpp
  src/physics/compound.cpp
  src/physics/carrier.cpp
  src/physics/hinged_chain.cpp
  src/physics/chain_impact.cpp
  src/physics/pinned_motion.cpp
  src/physics/impact_events.cpp)
target_include_directories(impulse_physics PUBLIC src)
target_link_libraries(impulse_physics PUBLIC Eigen3::Eigen)

# scenes: the benchmark's scenes, built in code and shared by the benchmark and the tests.
add_library(impulse_scenes STATIC src/scenes/bench_scenes.cpp)
target_link_libraries(impulse_scenes PUBLIC impulse_physics)

# lesson: lesson files (TOML) to a physics scene, with errors that name file, line and key.
set(IMPULSE_LESSON_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/lesson_error.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/lesson_warning.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/source_location.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/suggest.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/slips.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/toml_syntax.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/toml_prescan.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/placement.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/lesson_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/lesson_links_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/solver_choice.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/find_question.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/find_targets.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/inverse_question.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lesson/bundled_lessons.cpp)
add_library(impulse_lesson STATIC ${IMPULSE_LESSON_SOURCES})
target_link_libraries(impulse_lesson PUBLIC impulse_physics tomlplusplus::tomlplusplus)
target_compile_definitions(impulse_lesson PRIVATE
  IMPULSE_SOURCE_LESSONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lessons")

# explain: the worked solution, formatted from the solver's trace (never recomputed).
add_library(impulse_explain STATIC
  src/explain/format.cpp
  src/explain/body_data.cpp
  src/explain/chain_balance.cpp
  src/explain/solution_steps.cpp
  src/explain/json_report.cpp
  src/explain/stepped_summary.cpp
  src/explain/time_series.cpp
  src/explain/sheet_document.cpp
  src/explain/exercise_sheet.cpp
  src/explain/problem_sheet.cpp
  src/explain/answer_key.cpp
  src/explain/quiz_questions.cpp
  src/explain/lesson_echo.cpp
  src/explain/find_report.cpp)
target_link_libraries(impulse_explain PUBLIC impulse_lesson nlohmann_json::nlohmann_json)

# render: lessons to frames through OSMesa. The only module that touches OpenGL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
# Shaders and themes are compiled into the binary, so a moved or installed impulse still works.
set(IMPULSE_EMBEDDED_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shape.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/shape.frag)
set(IMPULSE_EMBEDDED_ASSETS
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/theme-light.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/theme-dark.toml)
set(IMPULSE_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Generates IMPULSE_GENERATED/HEADER holding each of FILES as a string (cmake/embed_text.cmake).
# The header is rewritten only when its text changes (so nothing recompiles for nothing); a
# stamp records that the step ran, so it does not run again until a file changes.
function(impulse_embed HEADER WHAT)
  add_custom_command(
    OUTPUT ${IMPULSE_GENERATED}/${HEADER}.stamp
    BYPRODUCTS ${IMPULSE_GENERATED}/${HEADER}
    COMMAND ${CMAKE_COMMAND} "-DFILES=$<JOIN:${ARGN},::>" -DOUT=${IMPULSE_GENERATED}/${HEADER}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMAND ${CMAKE_COMMAND} -E touch ${IMPULSE_GENERATED}/${HEADER}.stamp
    DEPENDS ${ARGN} cmake/embed_text.cmake
    COMMENT "Embedding ${WHAT}")
endfunction()
impulse_embed(embedded_shaders.hpp shaders ${IMPULSE_EMBEDDED_FILES})
impulse_embed(embedded_assets.hpp themes ${IMPULSE_EMBEDDED_ASSETS})
add_library(impulse_render STATIC
  src/render/offscreen_context.cpp
  src/render/font_atlas.cpp
  src/render/drawing.cpp
  src/render/canvas.cpp
  src/render/vector_figure.cpp
  src/render/svg_writer.cpp
  src/render/pdf_writer.cpp
  src/render/theme.cpp
  src/render/camera.cpp
  src/render/timeline.cpp
  src/render/render_settings.cpp
  src/render/frame_painter.cpp
  src/render/joint_painter.cpp
  src/render/weld_seam.cpp
  src/render/hanging_rope.cpp
  src/render/impact_window.cpp
  src/render/plate_text.cpp
  src/render/label_placer.cpp
  src/render/coincident_arrows.cpp
  src/render/readout_corner.cpp
  src/render/png_writer.cpp
  src/render/video_pipe.cpp
  src/render/render_job.cpp
  src/render/chart.cpp
  src/render/energy_chart.cpp
  src/render/overlay_arms.cpp
  src/render/overlay_friction.cpp
  src/render/overlay_incoming.cpp
  src/render/overlay_angles.cpp
  src/render/overlay_trail.cpp
  ${IMPULSE_GENERATED}/embedded_shaders.hpp.stamp
  ${IMPULSE_GENERATED}/embedded_assets.hpp.stamp)
target_include_directories(impulse_render PRIVATE ${IMPULSE_GENERATED})
target_link_libraries(impulse_render PUBLIC impulse_lesson PRIVATE PkgConfig::OSMESA PkgConfig::STB PNG::PNG
                      Threads::Threads)
target_compile_definitions(impulse_render PRIVATE
  IMPULSE_SOURCE_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")

# reference: Box2D 2.4 runs the same lessons, for the tests and `impulse compare`. Optional:
# without libbox2d-dev impulse builds without `compare` and the reference tests are skipped.
find_package(box2d 2.4 QUIET)
if(box2d_FOUND)
  add_library(impulse_reference STATIC tests/reference/box2d_reference.cpp)
  target_include_directories(impulse_reference PUBLIC tests)
  target_link_libraries(impulse_reference PUBLIC impulse_lesson PRIVATE box2d::box2d)
endif()

# The templates of `impulse new`, compiled in like the shaders and themes.
set(IMPULSE_LESSON_TEMPLATES
  ${CMAKE_CURRENT_SOURCE_DIR}/lessons/templates/two-balls.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/lessons/templates/boxes.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/lessons/templates/wall.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/lessons/templates/floor.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/lessons/templates/cradle.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/lessons/templates/wedge.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/lessons/templates/cue.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/lessons/templates/bullet.toml)
impulse_embed(embedded_templates.hpp "lesson templates" ${IMPULSE_LESSON_TEMPLATES})

# web: a lesson as a self-contained course page (impulse export). The page's template, style and
# script are compiled in; KaTeX is read from Debian's libjs-katex when a page is written.
impulse_embed(embedded_web.hpp "the course page"
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/web/page.html
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/web/page.css
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/web/page.js)
add_library(impulse_web STATIC
  src/web/page_data.cpp
  src/web/page_writer.cpp
  ${IMPULSE_GENERATED}/embedded_web.hpp.stamp)
target_include_directories(impulse_web PRIVATE ${IMPULSE_GENERATED})
target_link_libraries(impulse_web PUBLIC impulse_explain impulse_render)
add_executable(impulse
  src/cli/main.cpp
  src/cli/render_command.cpp
  src/cli/compare_command.cpp
  src/cli/bench_command.cpp
  src/cli/bench_measure.cpp
  src/cli/new_command.cpp
  src/cli/solver_flags.cpp
  src/cli/run_command.cpp
  src/cli/sheet_command.cpp
  src/cli/pdflatex.cpp
  src/cli/lesson_input.cpp
  src/cli/quiz.cpp
  src/cli/quiz_report.cpp
  src/cli/step_through.cpp
  src/cli/terminal_keys.cpp
  src/cli/export_command.cpp
  ${IMPULSE_GENERATED}/embedded_templates.hpp.stamp)
target_include_directories(impulse PRIVATE ${IMPULSE_GENERATED})
target_link_libraries(impulse PRIVATE impulse_explain impulse_render impulse_web impulse_scenes CLI11::CLI11)
target_compile_definitions(impulse PRIVATE IMPULSE_VERSION="${PROJECT_VERSION}")
if(box2d_FOUND)
  target_link_libraries(impulse PRIVATE impulse_reference)
  target_compile_definitions(impulse PRIVATE IMPULSE_HAVE_BOX2D)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(IMPULSE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Benchmarks print their figures; they are not tests (these machines are too noisy to time).
add_executable(render_bench bench/render_bench.cpp)
target_link_libraries(render_bench PRIVATE impulse_render PkgConfig::STB)
target_include_directories(render_bench PRIVATE src)
target_compile_definitions(render_bench PRIVATE IMPULSE_LESSONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lessons")
set_target_properties(render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# ---------------------------------------------------------------------------------------------
# Installed like any Debian tool: `cmake --install build --prefix P` or the .deb of `cpack -G DEB`.
# An installed impulse finds its lessons in ../share/impulse/lessons beside its bin/ folder
# (src/lesson/bundled_lessons.cpp), the themes' font in ../share/impulse/assets or Debian's
# fonts-dejavu-core, and KaTeX for its pages in Debian's libjs-katex.
include(GNUInstallDirs)
install(TARGETS impulse RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY lessons/ DESTINATION ${CMAKE_INSTALL_DATADIR}/impulse/lessons
        FILES_MATCHING PATTERN "*.toml" PATTERN "templates" EXCLUDE)
install(DIRECTORY lessons/templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/impulse/templates
        FILES_MATCHING PATTERN "*.toml")
install(FILES assets/theme-light.toml assets/theme-dark.toml DESTINATION ${CMAKE_INSTALL_DATADIR}/impulse/assets)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES lessons/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME lessons.md)

# The man page and the bash completion are written from the --help texts of the impulse just
# built (scripts/man-page.sh, scripts/bash-completion.sh), so they list every command and flag.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/impulse.1 ${CMAKE_CURRENT_BINARY_DIR}/impulse.1.gz
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/man-page.sh $<TARGET_FILE:impulse> ${CMAKE_CURRENT_BINARY_DIR}/impulse.1
          ${PROJECT_VERSION}
  COMMAND gzip -9nf -k ${CMAKE_CURRENT_BINARY_DIR}/impulse.1
  DEPENDS impulse scripts/man-page.sh
  COMMENT "Writing the man page impulse.1 from the --help texts")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/impulse.bash-completion
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/bash-completion.sh $<TARGET_FILE:impulse>
          ${CMAKE_CURRENT_BINARY_DIR}/impulse.bash-completion
  DEPENDS impulse scripts/bash-completion.sh
  COMMENT "Writing the bash completion from the --help texts")
add_custom_target(impulse_docs ALL
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/impulse.1.gz ${CMAKE_CURRENT_BINARY_DIR}/impulse.bash-completion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/impulse.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/impulse.bash-completion
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME impulse)

set(CPACK_PACKAGE_NAME impulse)
set(CPACK_PACKAGE_VENDOR "impulse")
set(CPACK_PACKAGE_CONTACT "impulse maintainers <impulse@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "2D rigid-body collisions, solved exactly and explained for teaching")
set(CPACK_PACKAGE_DESCRIPTION
    "impulse solves 2D collision exercises from small lesson files with an exact event-driven solver and\n"
    "prints the worked solution as a lecture's exercise sheet does; it renders lecture animations\n"
    "offscreen, writes exercise sheets, quizzes and self-contained course web pages.")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.org/impulse")
# The shared libraries (OSMesa, libpng, libstdc++, Box2D) from dpkg-shlibdeps; what impulse
# reads at run time by name: the DejaVu font for labels, KaTeX for `impulse export --html`.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, libjs-katex")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "chromium, texlive-latex-recommended")
include(CPack)
