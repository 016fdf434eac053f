find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(core_tests
  unit/test_packing.cpp
  unit/test_base_file.cpp
  unit/test_steady_state.cpp
  unit/test_stationarity.cpp
  unit/test_layer.cpp
  unit/test_correlation.cpp
  unit/test_block.cpp
  unit/test_keyword_args.cpp
  unit/test_runfile.cpp
  unit/test_analysis.cpp
  unit/test_breathing.cpp
  unit/test_blocking.cpp
  unit/test_pdf_shape.cpp
  unit/test_profile.cpp
  unit/test_hstop.cpp
  unit/test_axis_ticks.cpp
  unit/test_restart_record.cpp
)
target_link_libraries(core_tests PRIVATE chutecorr_core fitcorr_analysis fitcorr_report
                      GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

if(CHUTECORR_BUILD_PLUGIN AND LAMMPS_EXECUTABLE)
  add_subdirectory(lammps)
endif()

add_executable(fitcorr_cli_tests fitcorr/cli_runner.cpp fitcorr/test_cli.cpp fitcorr/test_cli_damaged.cpp
  fitcorr/test_cli_analyses.cpp)
target_include_directories(fitcorr_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit
  ${CMAKE_CURRENT_SOURCE_DIR}/fitcorr)
target_compile_definitions(fitcorr_cli_tests PRIVATE FITCORR="${CMAKE_BINARY_DIR}/fitcorr")
target_link_libraries(fitcorr_cli_tests PRIVATE chutecorr_core fitcorr_analysis nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(fitcorr_cli_tests fitcorr)
gtest_discover_tests(fitcorr_cli_tests DISCOVERY_TIMEOUT 60)

# No committed file names a machine path (logs archived with the paths they were made in).
add_test(NAME NoMachinePathsInCommittedFiles
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup/no_machine_paths.sh ${PROJECT_SOURCE_DIR})

# setup.sh never hides a failure (reuses the cached LAMMPS build of this configuration).
if(CHUTECORR_BUILD_PLUGIN AND LAMMPS_SOURCE_DIR)
  add_test(NAME SetupReportsBrokenBuild
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup/broken_build.sh ${PROJECT_SOURCE_DIR}
            ${LAMMPS_SOURCE_DIR})
  set_tests_properties(SetupReportsBrokenBuild PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# The h5py example of docs/run-file.md, run as it is printed there, against fitcorr.
if(CHUTECORR_BUILD_PLUGIN AND LAMMPS_EXECUTABLE)
  add_test(NAME PythonReadsTheRunFile
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/run_doc_example.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/lmp ${CMAKE_BINARY_DIR}/chuteplugin.so ${CMAKE_BINARY_DIR}/fitcorr)
  set_tests_properties(PythonReadsTheRunFile PROPERTIES TIMEOUT 300)
endif()
# The quick start's snippet (docs/quickstart.md) on LAMMPS's own bench/in.chute.
if(CHUTECORR_BUILD_PLUGIN AND LAMMPS_EXECUTABLE AND EXISTS "${LAMMPS_SOURCE_DIR}/bench/in.chute")
  add_test(NAME QuickStartSnippetRuns
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/quickstart.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/lmp ${CMAKE_BINARY_DIR}/chuteplugin.so ${CMAKE_BINARY_DIR}/fitcorr
            ${LAMMPS_SOURCE_DIR})
  set_tests_properties(QuickStartSnippetRuns PROPERTIES TIMEOUT 600)
endif()

# bench_script_test(NAME SCRIPT [ARGS...]): tests/bench/SCRIPT REPO BUILD [ARGS...], a bench script
# run on this build's LAMMPS and plugin (each in a folder of its own; 10 minutes at most)
function(bench_script_test name script)
  add_test(NAME ${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/${script} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endfunction()

# The bench scripts' shared preamble (bench/lib.sh): every script parses, and one that uses all
# of it (scratch folder, LAMMPS on 1 and on 2 ranks) runs to its summary line.
if(CHUTECORR_BUILD_PLUGIN AND LAMMPS_EXECUTABLE)
  add_test(NAME BenchScriptsRunOnTheSharedPreamble
    COMMAND bash -c "set -e; for f in '${PROJECT_SOURCE_DIR}'/bench/*.sh '${PROJECT_SOURCE_DIR}'/bench/validation/*.sh; do bash -n \"$f\"; done; for np in 1 2; do PREP=200 CHUTECORR_BUILD='${CMAKE_BINARY_DIR}' bash '${PROJECT_SOURCE_DIR}/bench/overhead_ratio.sh' $np 1 200 | grep -q \"NP $np: median ratio\"; done")
  set_tests_properties(BenchScriptsRunOnTheSharedPreamble PROPERTIES TIMEOUT 300)
  # bench/hstop_driver.sh killed part way through a pile goes on from its newest restart file
  bench_script_test(HstopDriverResumesAPileFromItsRestartFile hstop_driver_resumes.sh)
  # ... and from the older one when a kill cut the newest short (LAMMPS could not read it)
  bench_script_test(HstopDriverSkipsARestartFileCutShort hstop_driver_resumes.sh cut)
  # bench/validation/column.sh killed inside a chunk: on from its newest whole restart file
  bench_script_test(ColumnResumesFromTheNewestWholeRestartFile column_resumes.sh)
  # a column's run folder made anew from the repository (a new machine): column.sh goes on
  bench_script_test(ColumnFolderIsMadeAnewFromTheRepository column_from_git.sh)
  # Appendix B's size test: column.sh on a 40 d x 40 d base at h = 10 (SIDE, LAGS)
  bench_script_test(ColumnTakesALargerBaseAndAThinnerPile column_side.sh)
  # a study started twice stops at once; private copies never change under a running job
  bench_script_test(BenchStudiesLockTheirFolderAndKeepTheirCopiesApart study_lock.sh)
  # bench/equilibrate.sh: chunks filed and resumed; a step count that is no whole number refused
  bench_script_test(EquilibrateFilesItsChunksAndRefusesBadStepCounts equilibrate.sh)
  # replicate_state.sh makes a new state of inputs/states, whole or not at all, never over one
  bench_script_test(ReplicateStateNeverReplacesAState replicate_state.sh)
  # CONTINUE=undecided continues the undecided piles only
  bench_script_test(HstopDriverContinuesOnlyTheUndecidedPiles hstop_driver_continues.sh)
endif()

# docs/validation.md's h_stop brackets are fitcorr hstop's output on the committed 25-, 21- and 23-degree
# results.
add_test(NAME HstopTableIsRegenerated
  COMMAND bash -c "out=$('${CMAKE_BINARY_DIR}/fitcorr' hstop '${PROJECT_SOURCE_DIR}/bench/results/hstop_driver_t25.tsv' '${PROJECT_SOURCE_DIR}/bench/results/hstop_driver_t25_continued.tsv' --theta 25) && doc=$(cat '${PROJECT_SOURCE_DIR}/docs/validation.md') && [[ \"$doc\" == *\"$out\"* ]]")

add_test(NAME HstopTable21IsRegenerated
  COMMAND bash -c "out=$('${CMAKE_BINARY_DIR}/fitcorr' hstop '${PROJECT_SOURCE_DIR}/bench/results/hstop_driver_t21.tsv' '${PROJECT_SOURCE_DIR}/bench/results/hstop_driver_t21_continued.tsv' --theta 21) && doc=$(cat '${PROJECT_SOURCE_DIR}/docs/validation.md') && [[ \"$doc\" == *\"$out\"* ]]")

add_test(NAME HstopTable23IsRegenerated
  COMMAND bash -c "out=$('${CMAKE_BINARY_DIR}/fitcorr' hstop '${PROJECT_SOURCE_DIR}/bench/results/hstop_driver_t23.tsv' --theta 23) && doc=$(cat '${PROJECT_SOURCE_DIR}/docs/validation.md') && [[ \"$doc\" == *\"$out\"* ]]")

# The results of the pre-registered columns in docs/validation.md are columns_table.sh's rendering
# of the committed results.json (whose column objects the next test holds to the column logs).
add_test(NAME ColumnsTableIsRegenerated
  COMMAND bash -c "out=$(bash '${PROJECT_SOURCE_DIR}/bench/validation/columns_table.sh') && doc=$(cat '${PROJECT_SOURCE_DIR}/docs/validation.md') && [[ \"$doc\" == *\"$out\"* ]]")

# inputs/chute.in's mu(I) constants (-var rheology 1) are bench/rheology_fit.sh's fit of the
# committed rows.
add_test(NAME ChuteInRheologyDefaultsAreTheFit
  COMMAND bash ${PROJECT_SOURCE_DIR}/bench/rheology_fit.sh --check)

# a column ended without a stationary verdict is a miss without marks (registration item 7)
add_test(NAME ColumnWithoutAStationaryVerdictIsAMiss
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/column_miss.sh ${PROJECT_SOURCE_DIR})

# archive_column.sh keeps a column's ended and resumed logs, not the running chunk's
add_test(NAME ArchiveLeavesOutTheRunningChunksLog
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/archive_column.sh ${PROJECT_SOURCE_DIR})

# refit.sh rewrites the committed fits: one that fails part way cuts none of them
add_test(NAME RefitNeverCutsACommittedFit
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/refit.sh ${PROJECT_SOURCE_DIR})

# the pile's block means each session reports (bench/validation/stationarity.py --means)
add_test(NAME BlockMeansCountEachStepOnce
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/block_means.sh ${PROJECT_SOURCE_DIR})

# the authors' base tile cut from LAMMPS's bench/data.chute (bench/authors_tile.sh), never over it
add_test(NAME AuthorsTileCutsTheBaseAndNeverReplacesItsSource
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/authors_tile.sh ${PROJECT_SOURCE_DIR})

# moving a state onto the authors' base (bench/validation/rebase_state.py), never over its input
add_test(NAME RebaseStateKeepsTheLowestGrainsAndNeverReplacesItsInput
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/rebase_state.sh ${PROJECT_SOURCE_DIR})

# the forecast of when a relaxing column passes the registered rule (bench/validation/forecast.py)
add_test(NAME ForecastFindsTheRelaxationAndWhenTheRuleIsMet
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/forecast.sh ${PROJECT_SOURCE_DIR})

# the pile's correlation time in a column's window (bench/validation/correlation_time.py)
add_test(NAME CorrelationTimeOfAnAr1PileSpeed
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/correlation_time.sh ${PROJECT_SOURCE_DIR})

# what a session reports of a column (bench/validation/column_status.py), on a committed archive
add_test(NAME ColumnStatusReportsTheVerdictMeansAndForecast
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/column_status.sh ${PROJECT_SOURCE_DIR})

# issue #12's registered same-state test (bench/validation/same_state.py) on made-up replicas
add_test(NAME SameStateTestHasTheRegisteredBound
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/same_state.sh ${PROJECT_SOURCE_DIR})

# the figures of Table I's columns (issue #11, item 5) and their table are generated too: redrawn
# from the committed column archives, they must be the committed files (a finished column drawn
# without them, or a run that is no Table I column drawn as one, fails)
add_test(NAME ColumnsFiguresAreRegenerated
  COMMAND bash -c "out=$(mktemp -d) && CHUTECORR_BUILD='${CMAKE_BINARY_DIR}' bash '${PROJECT_SOURCE_DIR}/bench/validation/columns_figures.sh' \"$out\" > /dev/null && cmp \"$out/columns_lambda_yy.tsv\" '${PROJECT_SOURCE_DIR}/bench/results/columns_lambda_yy.tsv' && cmp \"$out/columns_lambda_yy_vs_I.svg\" '${PROJECT_SOURCE_DIR}/docs/figures/columns_lambda_yy_vs_I.svg' && cmp \"$out/columns_lambda_yy_vs_h_stop.svg\" '${PROJECT_SOURCE_DIR}/docs/figures/columns_lambda_yy_vs_h_stop.svg'; s=$?; rm -rf \"$out\"; exit $s")

# and Appendix A's sigma_y^2(0) against I (bench/appendix_a.sh), drawn from results.json and the
# same columns
add_test(NAME AppendixAFigureIsRegenerated
  COMMAND bash -c "out=$(mktemp -d) && CHUTECORR_BUILD='${CMAKE_BINARY_DIR}' bash '${PROJECT_SOURCE_DIR}/bench/appendix_a.sh' \"$out\" > /dev/null && cmp \"$out/sigma2_vs_I.tsv\" '${PROJECT_SOURCE_DIR}/bench/results/sigma2_vs_I.tsv' && cmp \"$out/sigma2_vs_I.svg\" '${PROJECT_SOURCE_DIR}/docs/figures/sigma2_vs_I.svg'; s=$?; rm -rf \"$out\"; exit $s")

# collect.sh writes its OUT whole or not at all, and never over one of its inputs
add_test(NAME CollectWritesItsOutputWholeOrNotAtAll
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/collect.sh ${PROJECT_SOURCE_DIR})

# bench/validation/results.json is generated: it must be what collect.sh makes of the committed
# fits and column logs (fails if either changed without the other).
add_test(NAME ValidationResultsAreRegenerated
  COMMAND bash -c "out=$(mktemp) && bash '${PROJECT_SOURCE_DIR}/bench/validation/collect.sh' \"$out\" && cmp \"$out\" '${PROJECT_SOURCE_DIR}/bench/validation/results.json'; s=$?; rm -f \"$out\"; exit $s")

# the README's and docs/reliability.md's counts of this suite are ctest's own: of the whole suite,
# so only where every part of it is built (a build without the plugin or LAMMPS counts fewer)
if(CHUTECORR_BUILD_PLUGIN AND LAMMPS_EXECUTABLE AND EXISTS "${LAMMPS_SOURCE_DIR}/bench/in.chute")
  add_test(NAME DocsCountTheSuiteAsCtestDoes
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup/doc_counts.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
endif()
