# Data-parallel training (src/train/distributed.cpp) on LibTorch's own c10d engine. Its headers
# need USE_C10D_GLOO / USE_C10D_NCCL, which LibTorch does not export, and Gloo's headers (Debian:
# libgloo-dev; libtorch_cpu links the shared libgloo). The file is compiled without the torch PCH
# so that these definitions cannot invalidate it. Without Gloo's headers the build still works and
# `pcmdm train --world-size N` says what is missing.
set(pcmdm_dist_src ${CMAKE_SOURCE_DIR}/src/train/distributed.cpp)
set(pcmdm_dist_defs "")
find_path(PCMDM_GLOO_INCLUDE_DIR gloo/config.h HINTS ${TORCH_INCLUDE_DIRS})
if(PCMDM_GLOO_INCLUDE_DIR)
  list(APPEND pcmdm_dist_defs USE_C10D_GLOO PCMDM_WITH_GLOO)
  target_include_directories(pcmdm_train PRIVATE ${PCMDM_GLOO_INCLUDE_DIR})
  find_library(PCMDM_GLOO_LIBRARY NAMES gloo)  # absent from LibTorch builds that link Gloo in
  if(PCMDM_GLOO_LIBRARY)
    target_link_libraries(pcmdm_train PUBLIC ${PCMDM_GLOO_LIBRARY})
  endif()
  # NCCL: only a CUDA LibTorch has ProcessGroupNCCL (in libtorch_cuda), and its header needs nccl.h.
  if(TARGET torch_cuda OR "${TORCH_LIBRARIES}" MATCHES "torch_cuda")
    find_path(PCMDM_NCCL_INCLUDE_DIR nccl.h HINTS ${TORCH_INCLUDE_DIRS} ENV NCCL_ROOT PATH_SUFFIXES include)
    if(PCMDM_NCCL_INCLUDE_DIR)
      list(APPEND pcmdm_dist_defs USE_C10D_NCCL PCMDM_WITH_NCCL)
      target_include_directories(pcmdm_train PRIVATE ${PCMDM_NCCL_INCLUDE_DIR})
    endif()
  endif()
  message(STATUS "pcmdm: data-parallel training with c10d (${pcmdm_dist_defs})")
else()
  message(WARNING "pcmdm: gloo headers not found (apt-get install libgloo-dev): "
                  "pcmdm train builds without data-parallel support")
endif()
set_source_files_properties(${pcmdm_dist_src} PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                            COMPILE_DEFINITIONS "${pcmdm_dist_defs}")

# The end-to-end data-parallel tests (tests/train/distributed_train_test.cpp) run the binary.
if(TARGET test_train)
  add_dependencies(test_train pcmdm)
endif()
