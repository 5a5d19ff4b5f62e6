# Repository-wide checks and the system/regression scenarios. Unit tests live beside their code.
add_subdirectory(repo)
