# kao: offline renderer for broadcast character animation of faces (NHK 1988 face surface model).
cmake_minimum_required(VERSION 3.20)
project(kao VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(KAO_BUILD_TESTS "Build the GoogleTest suites" ON)
# tools/test --sanitize: every target built with AddressSanitizer and UndefinedBehaviorSanitizer,
# undefined behaviour fatal (a test that meets it fails).
option(KAO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# tools/fuzz: the libFuzzer targets of tests/fuzz (clang only), sanitizers included.
option(KAO_FUZZ "Build the libFuzzer targets (tests/fuzz) with clang" OFF)
if(KAO_SANITIZE OR KAO_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(KAO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KAO_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# --- Dependencies (Debian 12 packages, installed by tools/setup) -------------------------------
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Imath REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Threads REQUIRED)
# Debian 12's CMake configs for OpenImageIO and OpenColorIO are broken (docs/ARCHITECTURE.md:
# Build): pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)

# --- Warnings for our own code only -----------------------------------------------------------
set(KAO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# A layer is a static library; it links only the layers below it (docs/ARCHITECTURE.md),
# so a call upward fails to link.
function(kao_layer name)
  cmake_parse_arguments(L "" "" "USES" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(kao_${name} STATIC ${srcs})
    target_include_directories(kao_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_options(kao_${name} PRIVATE ${KAO_WARNINGS})
    target_link_libraries(kao_${name} PUBLIC ${L_USES})
  else()  # a header-only layer
    add_library(kao_${name} INTERFACE)
    target_include_directories(kao_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(kao_${name} INTERFACE ${L_USES})
  endif()
endfunction()

kao_layer(base       USES Imath::Imath TBB::tbb)
kao_layer(surface    USES kao_base Eigen3::Eigen)
kao_layer(tessellate USES kao_surface TBB::tbb)
kao_layer(face       USES kao_surface)
kao_layer(expression USES kao_face kao_surface Eigen3::Eigen)
kao_layer(scene      USES kao_expression kao_face kao_surface)
# image: the pixel buffers (photos, textures, finished frames) that render fills and io reads and writes.
kao_layer(image      USES kao_base)
kao_layer(render     USES kao_image kao_tessellate kao_scene embree TBB::tbb)
# shaders/ implement render's shader interface; one model per file.
file(GLOB kao_shader_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.cpp)
add_library(kao_shaders STATIC ${kao_shader_srcs})
target_include_directories(kao_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(kao_shaders PRIVATE ${KAO_WARNINGS})
target_link_libraries(kao_shaders PUBLIC kao_render)
# io holds file formats only: the shot and face files, glTF and EXR, images and colour.
kao_layer(io         USES kao_image kao_scene kao_expression kao_face OpenEXR::OpenEXR OpenEXR::OpenEXRCore PkgConfig::OIIO PkgConfig::OCIO
                          nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
# batch: a shot loaded and bound (its shaders and lights) and the frame loop around it.
kao_layer(batch      USES kao_io kao_shaders)
# The face's two products beside rendering: the glTF export and the inspection pictures.
kao_layer(export     USES kao_batch)
kao_layer(inspection USES kao_batch)
# `kao edit`: the browser editor of a face's feature points, its page embedded (src/edit/page/).
# cpp-httplib (libcpp-httplib-dev): Debian builds it as a library, with its pkg-config file.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# Only the files that include httplib.h get its flags (its -D options change its classes' layout).
kao_layer(edit       USES kao_inspection kao_batch nlohmann_json::nlohmann_json)
target_link_libraries(kao_edit PRIVATE PkgConfig::HTTPLIB)
file(GLOB kao_edit_page CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/edit/page/*)
list(JOIN kao_edit_page "|" kao_edit_page_joined)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/edit/page_files.cpp
                   COMMAND ${CMAKE_COMMAND} "-DFILES=${kao_edit_page_joined}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/edit/page_files.cpp
                           -P ${CMAKE_CURRENT_SOURCE_DIR}/src/edit/embed_page.cmake
                   DEPENDS ${kao_edit_page} ${CMAKE_CURRENT_SOURCE_DIR}/src/edit/embed_page.cmake
                   COMMENT "Embedding the kao edit page" VERBATIM)
target_sources(kao_edit PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/edit/page_files.cpp)
target_link_libraries(kao_edit PUBLIC Threads::Threads)
kao_layer(cli        USES kao_edit kao_export kao_inspection kao_batch CLI11::CLI11)
target_compile_definitions(kao_base INTERFACE KAO_VERSION_STRING="${PROJECT_VERSION}")
# kao finds its run-time data (the OCIO config, the head model) relative to its own executable,
# no path compiled in (src/base/data_paths.h): installed, PREFIX/bin/kao reads PREFIX/share/kao;
# in the build tree, build/kao (and the tools and tests beside it) read build/share/kao, a link to
# the source tree's scenes/, which share/kao mirrors.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/share)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/share/kao SYMBOLIC)

add_executable(kao src/main.cpp)
target_compile_options(kao PRIVATE ${KAO_WARNINGS})
target_link_libraries(kao PRIVATE kao_cli)

# --- Install: `cmake --install build --prefix P` gives P/bin/kao and its data in P/share/kao ------
# The data kao reads on its own (the OCIO config, the head model with its MIT notice) and the
# demo shots with what they name (the lee face from the CC BY 3.0 head scan, with its notices in
# faces/lee; the expression library; the environment; the props), in scenes/' layout so the
# shots' relative paths hold.
install(TARGETS kao RUNTIME DESTINATION bin)
install(DIRECTORY scenes/ocio scenes/head-model scenes/demo scenes/expressions scenes/environments scenes/props
        DESTINATION share/kao)
install(DIRECTORY scenes/faces/lee DESTINATION share/kao/faces)

# --- Tools --------------------------------------------------------------------------------------
add_executable(kao_bench tools/src/bench.cpp tools/src/cycles_scene.cpp tools/src/cycles_meshes.cpp
               tools/src/image_error.cpp tools/src/expression_truth.cpp tools/src/motion_truth.cpp
               tools/src/photographer.cpp tools/src/arkit_shapes.cpp tools/src/ray_ceiling.cpp
               tools/src/edit_latency.cpp tools/src/likeness.cpp)
target_compile_options(kao_bench PRIVATE ${KAO_WARNINGS})
# The Cycles scene's patch atlas (export/patch_atlas); kao edit's server (--edit), whose client
# file compiles with httplib's flags as the tests' do; the likeness bench's views (inspection_views).
target_link_libraries(kao_bench PRIVATE kao_export kao_edit kao_inspection)
set_source_files_properties(tools/src/edit_latency.cpp PROPERTIES COMPILE_OPTIONS "${HTTPLIB_CFLAGS_OTHER}")
add_executable(kao_photograph tools/src/photograph.cpp tools/src/photographer.cpp)
target_compile_options(kao_photograph PRIVATE ${KAO_WARNINGS})
target_link_libraries(kao_photograph PRIVATE kao_io kao_render)
add_executable(kao_make_head_chart tools/src/make_head_chart.cpp)
target_compile_options(kao_make_head_chart PRIVATE ${KAO_WARNINGS})
target_link_libraries(kao_make_head_chart PRIVATE kao_io CLI11::CLI11)
add_executable(kao_make_arkit_library tools/src/make_arkit_library.cpp tools/src/arkit_shapes.cpp)
target_compile_options(kao_make_arkit_library PRIVATE ${KAO_WARNINGS})
target_link_libraries(kao_make_arkit_library PRIVATE kao_io kao_expression CLI11::CLI11)
add_executable(kao_make_environment tools/src/make_environment.cpp)
target_compile_options(kao_make_environment PRIVATE ${KAO_WARNINGS})
target_link_libraries(kao_make_environment PRIVATE kao_render OpenEXR::OpenEXR)

# --- Fuzzing: one libFuzzer binary for every reader (tests/support/fuzz_readers), run by tools/fuzz
if(KAO_FUZZ)
  add_executable(kao_fuzz tests/fuzz/reader_fuzz.cpp tests/support/fuzz_readers.cpp)
  target_include_directories(kao_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_compile_options(kao_fuzz PRIVATE ${KAO_WARNINGS})
  target_compile_definitions(kao_fuzz PRIVATE KAO_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(kao_fuzz PRIVATE kao_io)
  target_link_options(kao_fuzz PRIVATE -fsanitize=fuzzer)
endif()

# --- Tests: tests/ mirrors src/ -----------------------------------------------------------------
if(KAO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(ZLIB REQUIRED)  # the image input test writes PNG chunks by hand
  include(GoogleTest)
  file(GLOB_RECURSE kao_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  file(GLOB kao_test_support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/support/*.cpp)
  # The tools' measures that tests hold (tests/integration), compiled in beside the layers.
  add_executable(kao_tests ${kao_test_srcs} ${kao_test_support} tools/src/motion_truth.cpp
                 tools/src/cycles_scene.cpp tools/src/cycles_meshes.cpp tools/src/image_error.cpp)
  target_include_directories(kao_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR}/tools/src)
  target_compile_options(kao_tests PRIVATE ${KAO_WARNINGS})
  target_link_libraries(kao_tests PRIVATE kao_edit kao_export kao_inspection kao_batch GTest::gtest_main ZLIB::ZLIB)
  # The tests that talk HTTP (httplib's client) compile with its flags; the library comes with kao_edit.
  set_source_files_properties(tests/edit/edit_server_test.cpp tests/edit/edit_command_test.cpp
                              PROPERTIES COMPILE_OPTIONS "${HTTPLIB_CFLAGS_OTHER}")
  target_compile_definitions(kao_tests PRIVATE
    KAO_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" KAO_BINARY="$<TARGET_FILE:kao>"
    KAO_PHOTOGRAPH_BINARY="$<TARGET_FILE:kao_photograph>" KAO_BENCH_BINARY="$<TARGET_FILE:kao_bench>"
    KAO_ARKIT_LIBRARY_BINARY="$<TARGET_FILE:kao_make_arkit_library>")
  add_dependencies(kao_tests kao kao_photograph kao_make_arkit_library kao_bench)
  gtest_discover_tests(kao_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  # Render farm: a one-node Slurm cluster started by the test renders demo frames as a job array
  # (tools/farm slurm-submit); needs root or sudo, and installs slurm-wlm and munge when missing.
  add_test(NAME Farm.SlurmJobArrayMatchesLocalRender
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/farm/slurm_farm_test.sh $<TARGET_FILE:kao>)
  set_tests_properties(Farm.SlurmJobArrayMatchesLocalRender PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
  # The installed tree, moved, renders the demo from another folder with the source tree hidden
  # and no KAO_* variables; its binary names no source path.
  add_test(NAME Install.MovedTreeRendersTheDemo
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/install_test.sh ${CMAKE_COMMAND}
                   ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Install.MovedTreeRendersTheDemo PROPERTIES TIMEOUT 600)
  # kao edit in a real browser: headless chromium driven by puppeteer-core (tools/setup installs
  # both); skipped (exit 77) with a message when either is missing. Screenshots in the folder.
  add_test(NAME Edit.BrowserDragSaveAndError
           COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/tests/edit/edit_browser_test.js $<TARGET_FILE:kao>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/node ${CMAKE_CURRENT_BINARY_DIR}/edit-browser-test)
  set_tests_properties(Edit.BrowserDragSaveAndError PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  # Every include of kao's own code follows the layers of the kao_layer lines above (tools/check-layers).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME Architecture.IncludesFollowTheLayers
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/tools/layers_test.py ${CMAKE_CURRENT_SOURCE_DIR})
  # tools/bench --vs-cycles' equal-error arithmetic on made-up curves (tools/equal_error.py).
  add_test(NAME Tools.EqualErrorArithmetic
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/tools/equal_error_test.py)
  # The exported Cycles scene renders like kao's frame (lights' units, camera, textures); needs
  # Blender, skipped (exit 77) with a message without it.
  add_test(NAME Tools.CyclesFrameMatchesKao
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/tools/cycles_frame_test.py
                   ${CMAKE_CURRENT_SOURCE_DIR} $<TARGET_FILE:kao_bench> ${CMAKE_CURRENT_BINARY_DIR}/cycles-frame-test)
  set_tests_properties(Tools.CyclesFrameMatchesKao PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
