add_subdirectory(hal)
add_subdirectory(lib)
add_subdirectory(ports)
# The on-target test runtime (native on the host, QEMU on the chips): used by tests of every layer.
add_subdirectory(target_test)
add_subdirectory(apps)
