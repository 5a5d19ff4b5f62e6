# The parameter table (docs/parameters.md): structs, defaults and rows generated from schema/*.toml
# at build time for the host and both chips, by codegen/generate_params.py (standard-library
# Python). One file per group; adding a group file adds its header bluefoot/params/<group>_params.h.

# Generates the table of every *.toml in `schema_dir` into `out_dir`; sets <var> to the outputs.
function(bluefoot_generate_params var schema_dir out_dir)
  file(GLOB _schemas CONFIGURE_DEPENDS ${schema_dir}/*.toml)
  list(SORT _schemas)
  set(_outs ${out_dir}/bluefoot/params/all_params.h ${out_dir}/param_table.cpp)
  foreach(_s ${_schemas})
    get_filename_component(_g ${_s} NAME_WE)
    list(APPEND _outs ${out_dir}/bluefoot/params/${_g}_params.h)
  endforeach()
  set(_gen ${CMAKE_CURRENT_SOURCE_DIR}/codegen)
  add_custom_command(
    OUTPUT ${_outs}
    COMMAND ${Python3_EXECUTABLE} -B ${_gen}/generate_params.py --schema-dir ${schema_dir} --out ${out_dir}
    DEPENDS ${_schemas} ${_gen}/generate_params.py ${_gen}/param_schema.py
    COMMENT "Generating the parameter table from ${schema_dir}"
    VERBATIM)
  set(${var} ${_outs} PARENT_SCOPE)
endfunction()

set(PARAMS_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
bluefoot_generate_params(PARAMS_GEN ${CMAKE_CURRENT_SOURCE_DIR}/schema ${PARAMS_GEN_DIR})
bluefoot_firmware_library(bluefoot_params SOURCES src/param_table_access.cpp ${PARAMS_GEN})
target_include_directories(bluefoot_params PUBLIC ${PARAMS_GEN_DIR})

# The chip ELF that reads the table links no heap.
bluefoot_add_target_test(NAME params SOURCES src/params_target_test.cpp LIBS bluefoot_params)
bluefoot_add_heap_free_test(params.heap_free target_test_params)

if(NOT BLUEFOOT_TARGET STREQUAL "host")
  return()
endif()

# The access functions against a fixture table with every type (tests/fixtures), and the real
# table's invariants.
set(PARAMS_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fixture_generated)
bluefoot_generate_params(PARAMS_FIXTURE ${CMAKE_CURRENT_SOURCE_DIR}/tests/fixtures ${PARAMS_FIXTURE_DIR})
add_library(bluefoot_params_fixture STATIC src/param_table_access.cpp ${PARAMS_FIXTURE})
target_include_directories(bluefoot_params_fixture PUBLIC include ${PARAMS_FIXTURE_DIR})
bluefoot_project_flags(bluefoot_params_fixture)
bluefoot_firmware_flags(bluefoot_params_fixture)
bluefoot_add_gtest(bluefoot_params_fixture_test SOURCES src/param_table_fixture_test.cpp
                   LIBS bluefoot_params_fixture)
bluefoot_add_gtest(bluefoot_params_test SOURCES src/param_table_test.cpp LIBS bluefoot_params)

# The schema loader's refusals, the docs page being current, `tools/bluefoot params`.
bluefoot_add_pytest(params.schema ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_param_schema.py)
