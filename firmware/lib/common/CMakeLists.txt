bluefoot_firmware_library(bluefoot_common)

# The heap hook of the no-allocation tests (host only): link it into a gtest program and count with
# bluefoot::test::AllocationCounter (test/alloc_hook.h).
if(BLUEFOOT_TARGET STREQUAL "host")
  add_library(bluefoot_alloc_hook_test STATIC test/alloc_hook.cpp)
  target_include_directories(bluefoot_alloc_hook_test PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_options(bluefoot_alloc_hook_test INTERFACE
    -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=aligned_alloc,--wrap=posix_memalign)
  bluefoot_project_flags(bluefoot_alloc_hook_test)
  bluefoot_add_gtest(bluefoot_alloc_hook_self_test SOURCES test/alloc_hook_test.cpp
                     LIBS bluefoot_alloc_hook_test)
endif()
