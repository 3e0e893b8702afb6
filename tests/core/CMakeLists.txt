add_subdirectory(data)
add_subdirectory(signals)
add_subdirectory(eval)
