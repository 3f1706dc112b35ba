# libFuzzer harnesses (`make fuzz`, build-fuzz/ with Debian's clang): one per
# reader of outside bytes. The whole build then carries
# -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt); the
# harnesses link -fsanitize=fuzzer. Readers in LibTorch stages are compiled
# from their own sources rather than through the stage library, so fuzzing
# the keys reader does not build KSL-Net.
set(S ${CMAKE_SOURCE_DIR}/src)
set(IG_FUZZERS "")
function(ig_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${S} ${CMAKE_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE IG_SHARED_DIR="${IG_SHARED_DIR}")
  set(IG_FUZZERS ${IG_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

ig_fuzzer(fuzz_demo_h5 LIBS ig_data)
ig_fuzzer(fuzz_scores LIBS ig_vlm)
ig_fuzzer(fuzz_concept_spec LIBS ig_concepts)
ig_fuzzer(fuzz_llm_reply LIBS ig_concepts)
ig_fuzzer(fuzz_keys SOURCES ${S}/ground/keys_file.cpp LIBS ig_core)
ig_fuzzer(fuzz_png SOURCES ${S}/clip/image/png_image.cpp LIBS ig_core PNG::PNG)
ig_fuzzer(fuzz_bpe SOURCES ${S}/clip/text/bpe_tokenizer.cpp ${S}/clip/text/text_cleaning.cpp ${S}/clip/text/utf8.cpp
          ${S}/clip/text/unicode_tables.cpp LIBS ig_core ZLIB::ZLIB ${PCRE2_LIB})
ig_fuzzer(fuzz_hf_config SOURCES ${S}/clip/weights/hf_clip_folder.cpp LIBS ig_core ${TORCH_LIBRARIES})
ig_fuzzer(fuzz_safetensors SOURCES ${S}/clip/weights/safetensors_file.cpp LIBS ig_core ${TORCH_LIBRARIES})
ig_fuzzer(fuzz_torchscript SOURCES ${S}/clip/weights/torchscript_archive.cpp ${S}/clip/model/clip_config.cpp
          LIBS ig_core ${TORCH_LIBRARIES} ZLIB::ZLIB)
add_custom_target(fuzzers DEPENDS ${IG_FUZZERS})
