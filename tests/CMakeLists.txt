# Repository-wide checks and the system/regression scenarios. Unit tests live beside their code.
bluefoot_add_subdirectories()
