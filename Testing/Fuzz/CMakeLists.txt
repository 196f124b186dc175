# libFuzzer targets of dovr-render's own parsers, built on their own with clang
# (scripts/run-fuzz.sh): the transfer-function file parser, the command-line
# parser and the header checks in front of VTK's readers. Only those sources,
# which need no VTK:
#   cmake -S Testing/Fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14
# The main build replays the same inputs without libFuzzer (Examples/CMakeLists.txt).
cmake_minimum_required(VERSION 3.16)
project(dovrFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif ()

set(dovr_examples "${CMAKE_CURRENT_SOURCE_DIR}/../../Examples")
set(dovr_fuzz_flags
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g -O1)

function (dovr_add_fuzzer name)
  add_executable(dovr-fuzz-${name} Fuzz${name}.cxx ${ARGN})
  target_include_directories(dovr-fuzz-${name} PRIVATE "${dovr_examples}")
  target_compile_options(dovr-fuzz-${name} PRIVATE ${dovr_fuzz_flags} -Wall -Wextra -Wshadow)
  target_link_options(dovr-fuzz-${name} PRIVATE ${dovr_fuzz_flags})
endfunction ()

dovr_add_fuzzer(TransferFunction "${dovr_examples}/dovrPresets.cxx")
dovr_add_fuzzer(CommandLine "${dovr_examples}/dovrOptions.cxx" "${dovr_examples}/dovrPresets.cxx")
dovr_add_fuzzer(VolumeHeaders "${dovr_examples}/dovrVolumeHeaders.cxx")
