add_subdirectory(hal)
add_subdirectory(lib)
add_subdirectory(ports)
add_subdirectory(apps)
