# The throwaway PostgreSQL server of the team-mode suites (here, in tests/app and tests/ui), compiled once.
add_library(fs_pgtestserver STATIC pgtestserver.cpp)
target_link_libraries(fs_pgtestserver PUBLIC fs_common core Qt6::Test)
target_include_directories(fs_pgtestserver PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# tst_labelstore runs on SQLite and on a throwaway PostgreSQL server (pgtestserver.h).
fs_add_test(NAME tst_labelstore SOURCES tst_labelstore.cpp bothbackendstest.h oldschemadatabase.h LIBS core fs_pgtestserver)
fs_add_test(NAME tst_storebackend SOURCES tst_storebackend.cpp LIBS core)
fs_add_test(NAME tst_storemigration SOURCES tst_storemigration.cpp LIBS core fs_pgtestserver)
# Team roles, refused by the PostgreSQL server; the newest schema step's upgrade on both.
fs_add_test(NAME tst_storeroles SOURCES tst_storeroles.cpp bothbackendstest.h oldschemadatabase.h LIBS core fs_pgtestserver)
# Reliability: crash, concurrency, read-only and full-disk tests drive storeworker as a child.
add_executable(storeworker storeworker.cpp)
target_link_libraries(storeworker PRIVATE fs_common core)
fs_add_test(NAME tst_reliability SOURCES tst_reliability.cpp LIBS core TIMEOUT 300 COST 14
            DEFINES FS_STORE_WORKER="$<TARGET_FILE:storeworker>" DEPENDS storeworker)
fs_add_test(NAME tst_labelexchange SOURCES tst_labelexchange.cpp LIBS core fs_testfiles INCLUDES ../data)
fs_add_test(NAME tst_agreement SOURCES tst_agreement.cpp LIBS core)
# Team mode: work assignment (leases, agreement overlap) and live updates, on both backends.
fs_add_test(NAME tst_workassignment SOURCES tst_workassignment.cpp bothbackendstest.h oldschemadatabase.h LIBS core fs_pgtestserver)
fs_add_test(NAME tst_labelnotifier SOURCES tst_labelnotifier.cpp bothbackendstest.h LIBS core fs_pgtestserver
            DEFINES FS_STORE_WORKER="$<TARGET_FILE:storeworker>" DEPENDS storeworker)
# Load and fault tests: 20 annotator processes for 12 s on PostgreSQL (6 s on SQLite), then 5
# for 8 s through a server restart; about 30 s in all (longer by FS_TEAMLOAD_*_SECONDS).
add_executable(teamworker teamworker.cpp)
target_link_libraries(teamworker PRIVATE fs_common core)
fs_add_test(NAME tst_teamload SOURCES tst_teamload.cpp LIBS core fs_pgtestserver TIMEOUT 300 COST 30
            DEFINES FS_TEAM_WORKER="$<TARGET_FILE:teamworker>" DEPENDS teamworker)
# Failure-mode taxonomy: the value class and matcher, then the store's taxonomy on both backends
# (edits, upgrade, imports in CSV, JSON and ground truth, exports, copies).
fs_add_test(NAME tst_failuretaxonomy SOURCES tst_failuretaxonomy.cpp LIBS core)
fs_add_test(NAME tst_taxonomystore SOURCES tst_taxonomystore.cpp bothbackendstest.h oldschemadatabase.h LIBS core fs_pgtestserver fs_testfiles
            INCLUDES ../data)
fs_add_test(NAME tst_countinglabel SOURCES tst_countinglabel.cpp LIBS core)
