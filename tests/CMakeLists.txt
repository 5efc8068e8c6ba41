# Unit tests (doctest, one binary) and golden tests (scripted runs of the CLI).
add_library(scenec_test_support STATIC support/test_support.cpp)
target_link_libraries(scenec_test_support PUBLIC scenec_frontend scenec_passes scenec_backend)
target_include_directories(scenec_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(scenec_test_support PUBLIC SCENEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(scenec_tests
  unit/main.cpp
  unit/number_format_test.cpp
  unit/diagnostics_test.cpp
  unit/grammar_test.cpp
  unit/frontend_test.cpp
  unit/transform_test.cpp
  unit/passes_test.cpp
  unit/roundtrip_test.cpp
  unit/ir_printer_test.cpp
  unit/corpus_test.cpp
  unit/mesh_test.cpp
  unit/tessellate_test.cpp
  unit/bad_input_test.cpp
  unit/mitsuba_xml_test.cpp
  unit/mitsuba_values_test.cpp
  unit/mitsuba_lower_test.cpp
  unit/mitsuba_version_test.cpp
  unit/media_test.cpp
  unit/oracle_test.cpp
  unit/pbrt_to_mitsuba_test.cpp
  unit/lux_test.cpp
  unit/image_test.cpp
  unit/envmap_test.cpp
  unit/diff_test.cpp
  unit/joining_thread_test.cpp
  unit/chunked_vector_test.cpp
  unit/name_index_test.cpp
  unit/exr_header_test.cpp
)
target_link_libraries(scenec_tests PRIVATE scenec_test_support doctest::doctest OpenEXR::OpenEXR JPEG::JPEG ${STB_LIBRARY})
scenec_precompile(scenec_tests)
add_test(NAME unit COMMAND scenec_tests)
add_executable(image_tool support/image_tool.cpp)
target_link_libraries(image_tool PRIVATE scenec_frontend scenec_passes scenec_backend)
target_include_directories(image_tool PRIVATE ${CMAKE_SOURCE_DIR})
add_test(NAME hard-cases COMMAND bash ${CMAKE_SOURCE_DIR}/tests/hard_cases_test.sh $<TARGET_FILE:scenec>)
add_test(NAME assets COMMAND bash ${CMAKE_SOURCE_DIR}/tests/assets_test.sh $<TARGET_FILE:scenec> $<TARGET_FILE:image_tool>)
add_test(NAME golden COMMAND bash ${CMAKE_SOURCE_DIR}/tests/golden/run_golden.sh $<TARGET_FILE:scenec>)
add_test(NAME cli COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:scenec>)
add_test(NAME stream COMMAND bash ${CMAKE_SOURCE_DIR}/tests/stream_test.sh $<TARGET_FILE:scenec>)
add_test(NAME support-table COMMAND bash ${CMAKE_SOURCE_DIR}/tests/support_table_test.sh $<TARGET_FILE:scenec>)

# Fuzz targets: always built into fuzz_replay, with which the suite
# replays every kept input and the seeds; with SCENEC_FUZZ (clang: tests/fuzz/run.sh) also
# as libFuzzer binaries, one per target.
add_library(scenec_fuzz_targets STATIC fuzz/fuzz_targets.cpp)
target_link_libraries(scenec_fuzz_targets PUBLIC scenec_driver)
add_executable(fuzz_replay fuzz/replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE scenec_fuzz_targets)
add_test(NAME fuzz-regressions COMMAND bash ${CMAKE_SOURCE_DIR}/tests/fuzz/replay_test.sh $<TARGET_FILE:fuzz_replay>)
if(SCENEC_FUZZ)
  foreach(t pbrt lux stream mitsuba ply obj serialized image)
    add_executable(fuzz_${t} fuzz/libfuzzer_main.cpp fuzz/stb_instrumented.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE SCENEC_FUZZ_TARGET="${t}")
    target_link_libraries(fuzz_${t} PRIVATE scenec_fuzz_targets)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
add_test(NAME limits COMMAND bash ${CMAKE_SOURCE_DIR}/tests/limits_test.sh $<TARGET_FILE:scenec>)

# The render comparison harness's helper (tests/render/): prepares scenes for comparison
# renders and compares the images. The renders themselves need ../shared/refs.
add_executable(render_tool render/render_tool.cpp render/prep_pbrt.cpp render/prep_mitsuba.cpp render/image_compare.cpp)
target_link_libraries(render_tool PRIVATE scenec_frontend scenec_backend pugixml::pugixml)
target_include_directories(render_tool PRIVATE ${CMAKE_SOURCE_DIR})
add_test(NAME render COMMAND bash ${CMAKE_SOURCE_DIR}/tests/render/render_test.sh $<TARGET_FILE:scenec> $<TARGET_FILE:render_tool>)
