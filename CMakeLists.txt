cmake_minimum_required(VERSION 3.18)
project(infoground VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

find_package(Torch REQUIRED)
find_package(mujoco REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_library(OSMESA_LIB OSMesa REQUIRED)
find_path(HTTPLIB_INCLUDE httplib.h REQUIRED)
find_library(PCRE2_LIB pcre2-8 REQUIRED)  # CLIP tokenizer: \p{L} \p{N} classes
find_package(OpenSSL REQUIRED)  # SHA-256 fingerprints (core/files/sha256.h)

# `make test-asan` (build-asan/): AddressSanitizer + UndefinedBehaviorSanitizer
# on everything compiled here; the LibTorch stages are left out there
# (docs/reliability.md says why).
option(IG_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(IG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# `make fuzz` (build-fuzz/, clang): coverage instrumentation + ASan/UBSan on
# everything, and the harnesses of fuzz/.
option(IG_FUZZ "build the libFuzzer harnesses (clang)" OFF)
if(IG_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Torch's CMake config adds flags we do not want on non-torch targets; we
# link it only where a stage needs networks (see ig_stage TORCH).
set(IG_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "shared/ folder with fixtures")
configure_file(src/core/version.h.in ${CMAKE_BINARY_DIR}/generated/core/version.h @ONLY)

# One static library per pipeline stage, sources globbed from src/<stage>/,
# so adding a file never needs a CMake edit. A stage depends only on stages
# to its left (docs/architecture.md).
function(ig_stage name)
  cmake_parse_arguments(S "TORCH" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT srcs)  # a stage with no sources yet still links
    set(srcs ${CMAKE_BINARY_DIR}/generated/empty_${name}.cpp)
    file(WRITE ${srcs} "")
  endif()
  add_library(ig_${name} STATIC ${srcs})
  target_include_directories(ig_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(ig_${name} PUBLIC ${S_DEPS})
  target_compile_options(ig_${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  if(S_TORCH)
    target_link_libraries(ig_${name} PUBLIC ${TORCH_LIBRARIES})
    # <torch/torch.h> costs ~16 s per file here: precompile it once per stage.
    target_precompile_headers(ig_${name} PRIVATE <torch/torch.h>)
  endif()
endfunction()

set(H5_LIBS ${HDF5_CXX_LIBRARIES} ${HDF5_C_LIBRARIES})
ig_stage(core   DEPS nlohmann_json::nlohmann_json Threads::Threads OpenSSL::Crypto ZLIB::ZLIB)
target_include_directories(ig_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(ig_core PRIVATE IG_DATA_DIR="${CMAKE_SOURCE_DIR}")
ig_stage(data   DEPS ig_core ${H5_LIBS})
ig_stage(sim    DEPS ig_data mujoco::mujoco ${OSMESA_LIB} PNG::PNG)
# Captions of demo frames from the simulator state (docs/captions.md): no
# LibTorch, so the CLIP trainer's text side builds and tests in seconds.
ig_stage(captions DEPS ig_sim)
# Debian builds cpp-httplib as a compiled library with OpenSSL, zlib and
# brotli; its header must see the same CPPHTTPLIB_* defines (they change the
# classes' layout), which its pkg-config file supplies.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
ig_stage(concepts DEPS ig_core PkgConfig::HTTPLIB)
target_include_directories(ig_concepts SYSTEM PUBLIC ${HTTPLIB_INCLUDE})
ig_stage(vlm    DEPS ig_data ig_concepts)
# LibTorch helpers every network stage shares (training archives, thread counts).
ig_stage(nn     TORCH DEPS ig_core ${CMAKE_DL_LIBS})  # dl: OpenBLAS found at run time (nn/compute_threads.h)
ig_stage(clip   TORCH DEPS ig_nn ig_vlm ig_sim ig_captions PNG::PNG ZLIB::ZLIB ${PCRE2_LIB})
ig_stage(ground TORCH DEPS ig_nn ig_vlm)
find_package(OpenMP REQUIRED)  # policy: each data-parallel worker sets its own OpenMP thread count
ig_stage(policy TORCH DEPS ig_ground ig_sim ZLIB::ZLIB OpenMP::OpenMP_CXX)
ig_stage(eval   TORCH DEPS ig_policy ig_sim)
ig_stage(report TORCH DEPS ig_eval)  # HTML report: grounding results, key frames (replay), policy results (eval/: torch through its rollout header)

# The program. Subcommands register themselves (src/cli/command.h), so the
# cli sources go straight into the executable where static registrars survive.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(infoground ${cli_srcs})
target_link_libraries(infoground PRIVATE ig_report ig_eval ig_policy ig_ground ig_clip ig_captions ig_sim ig_vlm ig_concepts ig_data ig_core CLI11::CLI11)

# Tests: tests/<stage>/*.cpp become one executable per stage.
enable_testing()
include(GoogleTest)
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tests/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(stage ${dir} NAME)
    file(GLOB tsrcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    set(libs ig_${stage})
    if(stage STREQUAL "cli")
      set(libs ig_eval ig_ground ig_clip ig_sim)
    endif()
    if(stage STREQUAL "captions")  # counts captions in CLIP's BPE tokens (clip/text/bpe_tokenizer.h)
      set(libs ig_captions ig_clip)
    endif()
    if(tsrcs AND (TARGET ig_${stage} OR stage STREQUAL "cli"))
      add_executable(test_${stage} ${tsrcs})
      target_link_libraries(test_${stage} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
      target_compile_definitions(test_${stage} PRIVATE
        IG_SHARED_DIR="${IG_SHARED_DIR}" IG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
        IG_BINARY_DIR="${CMAKE_BINARY_DIR}" IG_PROGRAM="$<TARGET_FILE:infoground>")
      # libgomp reads OMP_WAIT_POLICY when it loads (core/runtime.h).
      gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
    endif()
  endif()
endforeach()
# CLI tests run the real program.
if(TARGET test_cli)
  add_dependencies(test_cli infoground)
endif()
# The report's browser test runs the real program too.
if(TARGET test_report)
  add_dependencies(test_report infoground)
endif()

# Benchmarks: bench/*.cpp, each its own program.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
foreach(b ${bench_srcs})
  get_filename_component(bn ${b} NAME_WE)
  add_executable(${bn} ${b})
  target_compile_definitions(${bn} PRIVATE IG_BENCH_DIR="${CMAKE_SOURCE_DIR}/bench")
  target_link_libraries(${bn} PRIVATE ig_eval ig_policy ig_ground ig_clip ig_sim ig_vlm ig_concepts ig_data ig_core benchmark::benchmark)
endforeach()

if(IG_FUZZ)
  add_subdirectory(fuzz)
endif()
