# tst_labelstore runs on SQLite and on a throwaway PostgreSQL server (pgtestserver.h).
fs_add_test(NAME tst_labelstore SOURCES tst_labelstore.cpp pgtestserver.cpp LIBS core)
fs_add_test(NAME tst_storebackend SOURCES tst_storebackend.cpp LIBS core)
fs_add_test(NAME tst_storemigration SOURCES tst_storemigration.cpp pgtestserver.cpp LIBS core)
# Reliability: crash, concurrency, read-only and full-disk tests drive storeworker as a child.
add_executable(storeworker storeworker.cpp)
target_link_libraries(storeworker PRIVATE fs_common core)
fs_add_test(NAME tst_reliability SOURCES tst_reliability.cpp LIBS core TIMEOUT 300)
add_dependencies(tst_reliability storeworker)
target_compile_definitions(tst_reliability PRIVATE FS_STORE_WORKER="$<TARGET_FILE:storeworker>")
fs_add_test(NAME tst_labelexchange SOURCES tst_labelexchange.cpp ../data/testfiles.cpp LIBS core)
target_include_directories(tst_labelexchange PRIVATE ../data)
fs_add_test(NAME tst_agreement SOURCES tst_agreement.cpp LIBS core)
