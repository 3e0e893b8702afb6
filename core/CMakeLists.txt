# The engine: no widgets, no GUI. find_package of Widgets/Gui/Charts must never appear here.
find_package(Qt6 REQUIRED COMPONENTS Core Sql)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc imgcodecs videoio)
# Eigen parallelises its matrix products with OpenMP; the detectors train on both cores.
find_package(OpenMP REQUIRED COMPONENTS CXX)
# The parquet decoder (core/data/parquet) inflates pages with Debian's snappy, zstd and zlib.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FS_PARQUET_CODECS REQUIRED IMPORTED_TARGET GLOBAL snappy libzstd zlib)

# One static library per folder, in the layer order of docs/architecture.md ("Layers of core/"):
# each links only the layers below it and sees, through its own include folder of links, only its
# own and lower folders' headers, so a wrong-way include fails the build (scripts/check-tree
# stays as a backstop). `core` is every layer together, what ui/, app/, python/, tests/ and
# bench/ link.
fs_pch_owner(fs_pch_core LIBRARY HEADERS ${FS_PCH_CORE}
  LIBS Qt6::Core Qt6::Sql Eigen3::Eigen OpenMP::OpenMP_CXX)

set(FS_LAYER_INCLUDES "${CMAKE_CURRENT_BINARY_DIR}/layers")
function(fs_core_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;BELOW" ${ARGN})
  add_library(core_${name} STATIC ${ARG_SOURCES})
  set(visible "${FS_LAYER_INCLUDES}/${name}")
  file(MAKE_DIRECTORY "${visible}")
  foreach(folder ${name} ${ARG_BELOW})
    if(NOT EXISTS "${visible}/${folder}")
      file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/${folder}" "${visible}/${folder}" SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(core_${name} PUBLIC "${visible}")
  fs_use_pch(core_${name} fs_pch_core)
  fs_use_unity(core_${name})
  set(below "")
  foreach(folder ${ARG_BELOW})
    list(APPEND below core_${folder})
  endforeach()
  target_link_libraries(core_${name}
    PUBLIC ${below} fs_common Qt6::Core Qt6::Sql Eigen3::Eigen OpenMP::OpenMP_CXX
           OpenCV::core OpenCV::imgproc OpenCV::imgcodecs OpenCV::videoio)
endfunction()

fs_core_layer(data
  SOURCES
    data/dataerror.cpp
    data/framecache.cpp
    data/hdf5access.cpp
    data/hdf5dataset.cpp
    data/hdf5trajectoryscan.cpp
    data/lowdimfeatures.cpp
    data/hdf5camerascan.cpp
    data/hdf5groupscan.cpp
    data/naturalorder.cpp
    data/rolloutdataset.cpp
    data/rolloutwriter.cpp
    data/datasetsummary.cpp
    data/datasetconversion.cpp
    data/contactsheet.cpp
    data/datasetfingerprint.cpp
    data/timeaxis.cpp
    data/timesteplabels.cpp
    data/principalcomponents.cpp
    data/featureoverview.cpp
    data/pi0jsonldataset.cpp
    data/rolloutcollection.cpp
    data/videoframereader.cpp
    data/parquet/compactreader.cpp
    data/parquet/parquetmetadata.cpp
    data/parquet/parquetcodec.cpp
    data/parquet/rlehybrid.cpp
    data/parquet/columnvalues.cpp
    data/parquet/valuecursor.cpp
    data/parquet/columnvaluesbuilder.cpp
    data/parquet/chunkpagereader.cpp
    data/parquet/columnchunkdecoder.cpp
    data/parquet/parquetfile.cpp
    data/parquet/columnarfile.cpp
    data/lerobotmeta.cpp
    data/lerobotcolumns.cpp
    data/lerobotdataset.cpp
)
target_link_libraries(core_data PRIVATE PkgConfig::FS_PARQUET_CODECS)
fs_core_layer(conformal
  SOURCES
    conformal/functionalband.cpp
)
fs_core_layer(sim
  BELOW data conformal
  SOURCES
    sim/tasklibrary.cpp
    sim/policyprofile.cpp
    sim/tabletopenv.cpp
    sim/scriptedpolicy.cpp
    sim/featuremap.cpp
    sim/calibratedlatent.cpp
    sim/framerenderer.cpp
    sim/episodesimulator.cpp
    sim/rolloutsimulator.cpp
)
fs_core_layer(eval
  BELOW data conformal
  SOURCES
    eval/auroc.cpp
    eval/auditestimate.cpp
    eval/studentt.cpp
    eval/metrics.cpp
    eval/detectionoutcome.cpp
    eval/clusteragreement.cpp
)
fs_core_layer(signals
  BELOW data conformal sim eval
  SOURCES
    signals/actionsignals.cpp
    signals/weaksupervision.cpp
)
fs_core_layer(model
  BELOW data conformal sim eval signals
  SOURCES
    model/datasetarrays.cpp
    model/bandfile.cpp
    model/detectorconfig.cpp
    model/network.cpp
    model/mlpnetwork.cpp
    model/lstmnetwork.cpp
    model/loss.cpp
    model/detector.cpp
    model/trainer.cpp
    model/trainingdata.cpp
    model/onlinemonitor.cpp
    model/tasknormalizer.cpp
    model/taskprojection.cpp
    model/trajectorymethod.cpp
)
fs_core_layer(store
  BELOW data conformal sim eval signals model
  SOURCES
    store/annotation.cpp
    store/countinglabel.cpp
    store/labeltime.cpp
    store/annotationcodec.cpp
    store/storeerror.cpp
    store/sqlitesupport.cpp
    store/storebackend.cpp
    store/teamroles.cpp
    store/projectlocations.cpp
    store/schemamigrator.cpp
    store/labelstorerows.cpp
    store/labelstore.cpp
    store/labelstoreevents.cpp
    store/labelstoreroles.cpp
    store/labelstorerecords.cpp
    store/annotationvalidation.cpp
    store/failuretaxonomy.cpp
    store/taxonomystore.cpp
    store/moderesolver.cpp
    store/storemigration.cpp
    store/datasetregistration.cpp
    store/labelcsv.cpp
    store/labelexport.cpp
    store/lerobotlabels.cpp
    store/labelstudioformat.cpp
    store/elanformat.cpp
    store/labelimport.cpp
    store/agreement.cpp
    store/workassignment.cpp
    store/claimledger.cpp
    store/workqueue.cpp
    store/labelchangenotifier.cpp
)
fs_core_layer(modes
  BELOW data conformal sim eval signals model
  SOURCES
    modes/modefeatures.cpp
    modes/modeclustering.cpp
    modes/permodemetrics.cpp
    modes/modediscovery.cpp
)
fs_core_layer(active
  BELOW data conformal sim eval signals model store modes
  SOURCES
    active/selection.cpp
    active/annotationcost.cpp
    active/strategybandit.cpp
    active/embeddingclusters.cpp
    active/rankingexplanation.cpp
    active/activelearning.cpp
    active/auditset.cpp
    active/knownlabels.cpp
    active/roundjobs.cpp
    active/auditestimates.cpp
    active/recordedversions.cpp
    active/roundassessment.cpp
    active/queueranking.cpp
    active/roundmodes.cpp
    active/randomreference.cpp
    active/trainingphase.cpp
    active/roundmodel.cpp
)
fs_core_layer(experiment
  BELOW data conformal sim eval signals model store modes active
  SOURCES
    experiment/logpzo.cpp
    experiment/experimentsplit.cpp
    experiment/scoretable.cpp
    experiment/jsonfiles.cpp
    experiment/experimentevaluation.cpp
    experiment/curvelabels.cpp
    experiment/learningcurve.cpp
    experiment/learningcurverunner.cpp
    experiment/learningcurvesummary.cpp
    experiment/pairedstatistics.cpp
    experiment/learningcurvereport.cpp
    experiment/experimentmethods.cpp
    experiment/experimenttables.cpp
    experiment/shardspec.cpp
    experiment/paralleljobs.cpp
    experiment/experimentmanifest.cpp
    experiment/experimentcells.cpp
    experiment/experimentrunner.cpp
    experiment/experimentmerge.cpp
    experiment/realismstatistics.cpp
    experiment/realismdetection.cpp
    experiment/realismunits.cpp
    experiment/realismresampling.cpp
    experiment/realism.cpp
    experiment/realisminterval.cpp
    experiment/realismentries.cpp
    experiment/realismcomparison.cpp
    experiment/realismjson.cpp
    experiment/modeanalysis.cpp
    experiment/modeanalysisreport.cpp
    experiment/transferinputs.cpp
    experiment/transferhead.cpp
    experiment/transfertasknorm.cpp
    experiment/transferfused.cpp
    experiment/transfertaskremoval.cpp
    experiment/transferselection.cpp
    experiment/transferensemble.cpp
    experiment/transfernovelty.cpp
    experiment/transfermethods.cpp
    experiment/transferreport.cpp
)
# The label store's schema steps, compiled in (one place for every backend).
qt_add_resources(core_store "schema"
  PREFIX "/failurespot"
  BASE "${PROJECT_SOURCE_DIR}/resources"
  FILES "${PROJECT_SOURCE_DIR}/resources/schema/001_initial.sql"
        "${PROJECT_SOURCE_DIR}/resources/schema/002_failure_mode.sql"
        "${PROJECT_SOURCE_DIR}/resources/schema/003_claims.sql"
        "${PROJECT_SOURCE_DIR}/resources/schema/004_failure_taxonomy.sql"
        "${PROJECT_SOURCE_DIR}/resources/schema/005_timesteps_watched.sql"
        "${PROJECT_SOURCE_DIR}/resources/schema/006_team_roles.sql"
        "${PROJECT_SOURCE_DIR}/resources/schema/006_team_roles.pgsql"
        "${PROJECT_SOURCE_DIR}/resources/schema/007_event_author.sql"
        "${PROJECT_SOURCE_DIR}/resources/schema/007_event_author.pgsql")
# HDF5 is data/'s alone (hdf5access wraps it).
target_include_directories(core_data SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(core_data PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(core_data PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})

add_library(core INTERFACE)
target_include_directories(core INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(core INTERFACE core_experiment)
