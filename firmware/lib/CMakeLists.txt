# Portable firmware libraries: no heap, no exceptions, no RTTI, float32; no HAL or OS header.
# Each builds for host, tm4c123 and rm48. Every sub-folder with a CMakeLists.txt is a library.
bluefoot_add_subdirectories()
