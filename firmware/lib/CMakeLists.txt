# Portable firmware libraries: no heap, no exceptions, no RTTI, float32; no HAL or OS header.
# Each builds for host, tm4c123 and rm48. Add one add_subdirectory() per library.
add_subdirectory(common)
