# Host programs behind tools/bluefoot (C++ command-line front ends of the libraries).
bluefoot_add_subdirectories()
