# libFuzzer targets for every parser that reads outside input (docs/RELIABILITY.md). Configured
# with -DPCMDM_FUZZ=ON and clang; `cmake --build DIR --target fuzz` builds them all, and
# scripts/fuzz.sh runs each for a set time on its seed corpus (fuzz/corpus/<target>/).
# None links LibTorch: the torch-side inputs are fuzzed through their plain-C++ parsing layer.
add_custom_target(fuzz)

function(pcmdm_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp ${F_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS} nlohmann_json::nlohmann_json)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz fuzz_${name})
endfunction()

pcmdm_fuzz_target(bvh LIBS pcmdm_io)
pcmdm_fuzz_target(gltf LIBS pcmdm_io)
pcmdm_fuzz_target(npy LIBS pcmdm_io)
pcmdm_fuzz_target(npz LIBS pcmdm_io)
pcmdm_fuzz_target(safetensors LIBS pcmdm_io)
pcmdm_fuzz_target(checkpoint LIBS pcmdm_io ZLIB::ZLIB
                  SOURCES ${CMAKE_SOURCE_DIR}/src/train/checkpoint_integrity.cpp)
pcmdm_fuzz_target(babel_json LIBS pcmdm_data)
pcmdm_fuzz_target(dataset_file LIBS pcmdm_data)
pcmdm_fuzz_target(wordnet LIBS pcmdm_util
                  SOURCES ${CMAKE_SOURCE_DIR}/src/text/wordnet.cpp)
pcmdm_fuzz_target(prompt_json LIBS pcmdm_util
                  SOURCES ${CMAKE_SOURCE_DIR}/src/sampling/prompt.cpp)
pcmdm_fuzz_target(http_request LIBS pcmdm_export
                  SOURCES ${CMAKE_SOURCE_DIR}/src/serve/api_requests.cpp
                          ${CMAKE_SOURCE_DIR}/src/sampling/prompt.cpp
                          ${CMAKE_SOURCE_DIR}/src/sampling/sampler_info.cpp)
pcmdm_fuzz_target(http_framing SOURCES ${CMAKE_SOURCE_DIR}/src/serve/http_framing.cpp)

# Writes the seed corpus from the project's own writers (valid files to mutate from).
add_executable(fuzz_make_seeds ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.cpp
               ${CMAKE_SOURCE_DIR}/src/train/checkpoint_integrity.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fuzz_make_seeds PRIVATE pcmdm_data pcmdm_io ZLIB::ZLIB)
