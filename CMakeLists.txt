# scenec: a compiler for physically-based rendering scenes.
# The targets mirror the pipeline: grammar (header-only) -> frontend -> ir -> passes -> backend -> driver.
cmake_minimum_required(VERSION 3.20)
project(scenec VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Release is -O2 without debug info: debug info cost a quarter of the compile time, and the
# test command builds everything twice on CI's two cores (RelWithDebInfo still gives it).
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SCENEC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SCENEC_SANITIZE)
  # Unoptimized, with line tables for the reports: ASan + UBSan at -O2 compiled 3.5x slower
  # (pbrt_to_mitsuba.cpp 80 s against 22 s), more than the slower tests give back
  # (measured: build 8.7 min + tests 2.2 min at -O2, 3.1 + 3.1 at -O0).
  set(CMAKE_CXX_FLAGS_RELEASE "-O0 -g1 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O0 -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # ir/name_index.hpp checks every answer against the linear search.
  add_compile_definitions(SCENEC_FREE_AT_EXIT SCENEC_CHECK_NAME_INDEX)
endif()
# libFuzzer (tests/fuzz/run.sh, with clang): coverage for every file, the sanitizers, and
# the fuzz_<target> binaries (tests/CMakeLists.txt).
option(SCENEC_FUZZ "Build the libFuzzer targets (clang) with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SCENEC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(SCENEC_FREE_AT_EXIT FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Precompiled standard, fmt and Eigen headers: parsing them took about 2 s of the 4 to 10 s
# each file compiles in, and the test command builds everything twice (normal and
# sanitized) on CI's two cores. Each target that uses them builds its own.
option(SCENEC_PCH "Precompile the common library headers" ON)
function(scenec_precompile target)
  if(SCENEC_PCH)
    target_precompile_headers(${target} PRIVATE <algorithm> <cmath> <cstdint> <filesystem> <functional> <map> <memory>
                              <optional> <set> <string> <string_view> <vector> <fmt/format.h> <Eigen/Dense>)
  endif()
endfunction()

find_package(pegtl REQUIRED)
find_package(pugixml REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(doctest REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(JPEG REQUIRED)  # libjpeg-turbo: JPEG pixels (frontend/image/jpeg_decoder.hpp)
# Debian's libstb-dev builds stb_image and stb_image_write into libstb.so.
find_library(STB_LIBRARY stb REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)

# ir: the typed scene model, diagnostics, numbers, the IR printer. No format knowledge.
add_library(scenec_ir STATIC
  ir/diagnostics.cpp
  ir/number_format.cpp
  ir/params.cpp
  ir/scene.cpp
  ir/ir_printer.cpp
  ir/source_manager.cpp
  ir/image.cpp
  ir/read_policy.cpp
)
target_include_directories(scenec_ir PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(scenec_ir PUBLIC Eigen3::Eigen fmt::fmt ZLIB::ZLIB)
scenec_precompile(scenec_ir)

# frontend: syntax (grammar/) lowered into the IR in the source dialect.
add_library(scenec_frontend STATIC
  frontend/pbrt/pbrt_tokens.cpp
  frontend/pbrt/pbrt_window.cpp
  frontend/pbrt/pbrt_execute.cpp
  frontend/pbrt/pbrt_directives.cpp
  frontend/pbrt/graphics_state.cpp
  frontend/pbrt/transform_ops.cpp
  frontend/pbrt/pbrt_version.cpp
  frontend/format_detect.cpp
  frontend/mesh/ply_reader.cpp
  frontend/mesh/obj_reader.cpp
  frontend/mesh/serialized_reader.cpp
  frontend/mitsuba/xml_tree.cpp
  frontend/mitsuba/xml_values.cpp
  frontend/mitsuba/mitsuba_lower.cpp
  frontend/image/image_reader.cpp
  frontend/image/image_bounds.cpp
  frontend/image/exr_header_check.cpp
  frontend/image/exr_chunk_check.cpp
  frontend/image/stb_input_checks.cpp
  frontend/image/jpeg_decoder.cpp
)
target_link_libraries(scenec_frontend PUBLIC scenec_ir taocpp::pegtl pugixml::pugixml PRIVATE OpenEXR::OpenEXR OpenEXR::OpenEXRCore JPEG::JPEG ${STB_LIBRARY})
scenec_precompile(scenec_frontend)

# passes: IR -> IR transformations, one job per file.
add_library(scenec_passes STATIC
  passes/pbrt_schema.cpp
  passes/check_pbrt_params.cpp
  passes/check_mesh_arrays.cpp
  passes/roughness.cpp
  passes/plugin_edit.cpp
  passes/plugin_walk.cpp
  passes/legalize_pbrt.cpp
  passes/pbrt_upgrade.cpp
  passes/pbrt_downgrade.cpp
  passes/pass_manager.cpp
  passes/pbrt_pipeline.cpp
  passes/mitsuba_to_pbrt.cpp
  passes/mitsuba_version.cpp
  passes/mitsuba_sigma_t.cpp
  passes/mitsuba_plugins.cpp
  passes/check_mitsuba_params.cpp
  passes/sun_position.cpp
  passes/lux_to_pbrt.cpp
  passes/pbrt_to_lux.cpp
  passes/lux_image_v.cpp
  passes/plan_assets.cpp
  passes/mark_environment_maps.cpp
  passes/inline_ply_meshes.cpp
  passes/inline_spectrum_files.cpp
  passes/mesh_normals.cpp
  passes/v3_mix_amount.cpp
  passes/v3_spectra_as_rgb.cpp
  passes/gray_spectrum_textures.cpp
  passes/pbrt_to_mitsuba.cpp
  passes/plan_mitsuba_meshes.cpp
  passes/plan_ply_meshes.cpp
  passes/plan_include_files.cpp
  passes/tessellate.cpp
  passes/photometry.cpp
  passes/envmap_resample.cpp
  passes/diff/observables.cpp
  passes/diff/scene_diff.cpp
)
target_link_libraries(scenec_passes PUBLIC scenec_ir)
scenec_precompile(scenec_passes)

# backend: pretty-printers, one per target.
add_library(scenec_backend STATIC
  backend/pbrt/pbrt_writer.cpp
  backend/output_sink.cpp
  backend/output_folders.cpp
  backend/mesh/ply_writer.cpp
  backend/mitsuba/mitsuba_writer.cpp
  backend/image/image_writer.cpp
)
target_link_libraries(scenec_backend PUBLIC scenec_ir Threads::Threads PRIVATE OpenEXR::OpenEXR ${STB_LIBRARY})
scenec_precompile(scenec_backend)

# driver: the command line, as a library (the fuzz targets drive the same conversions)
# and the executable.
add_library(scenec_driver STATIC
  driver/options.cpp
  driver/pipeline.cpp
  driver/conversion_steps.cpp
  driver/streamed_conversion.cpp
  driver/lux_scan.cpp
  driver/window_merge.cpp
  driver/support_table.cpp
  driver/asset_files.cpp
  driver/progress_line.cpp
  driver/diff_command.cpp
)
target_link_libraries(scenec_driver PUBLIC scenec_frontend scenec_passes scenec_backend CLI11::CLI11)
target_compile_definitions(scenec_driver PUBLIC SCENEC_VERSION="${PROJECT_VERSION}")
scenec_precompile(scenec_driver)
add_executable(scenec driver/main.cpp)
target_link_libraries(scenec PRIVATE scenec_driver)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)

# The pbrt and Mitsuba plugin tables, embedded as string literals (passes/pbrt_schema.cpp).
set(SCHEMA_INC ${CMAKE_BINARY_DIR}/generated/pbrt_schema_data.inc)
add_custom_command(
  OUTPUT ${SCHEMA_INC}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SCHEMA_INC} -DV3=${CMAKE_SOURCE_DIR}/passes/schema/pbrt-v3.params
          -DV4=${CMAKE_SOURCE_DIR}/passes/schema/pbrt-v4.params -DM06=${CMAKE_SOURCE_DIR}/passes/schema/mitsuba-0.6.params
          -DM3=${CMAKE_SOURCE_DIR}/passes/schema/mitsuba-3.params -DLUX=${CMAKE_SOURCE_DIR}/passes/schema/lux.params
          -P ${CMAKE_SOURCE_DIR}/passes/schema/embed.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/passes/schema/pbrt-v3.params ${CMAKE_SOURCE_DIR}/passes/schema/pbrt-v4.params
          ${CMAKE_SOURCE_DIR}/passes/schema/mitsuba-0.6.params ${CMAKE_SOURCE_DIR}/passes/schema/mitsuba-3.params
          ${CMAKE_SOURCE_DIR}/passes/schema/lux.params
          ${CMAKE_SOURCE_DIR}/passes/schema/embed.cmake)
target_sources(scenec_passes PRIVATE ${SCHEMA_INC})
target_include_directories(scenec_passes PRIVATE ${CMAKE_BINARY_DIR}/generated)
