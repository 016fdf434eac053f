# What only fitcorr uses: the analysis of a run file (fits, error bars, the blocking analysis).
# The plugin builds without it.
add_library(fitcorr_analysis STATIC analysis.cpp fit.cpp blocking.cpp pdf_shape.cpp hstop.cpp
            text_file.cpp)
target_include_directories(fitcorr_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fitcorr_analysis PUBLIC chutecorr_core Eigen3::Eigen)
target_compile_options(fitcorr_analysis PRIVATE -Wall -Wextra)
# GCC 12 warns of an uninitialised register inside Eigen's own AVX-512 reduction when fit.cpp is
# built with -march=native (a known false positive in the system header): keep the build clean.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(fit.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()

add_library(fitcorr_report STATIC report.cpp replicas.cpp svg.cpp heatmap.cpp axis_ticks.cpp
            import_text.cpp)
target_include_directories(fitcorr_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fitcorr_report PUBLIC fitcorr_analysis chutecorr_core nlohmann_json::nlohmann_json)

add_executable(fitcorr fitcorr_main.cpp)
target_link_libraries(fitcorr PRIVATE fitcorr_report CLI11::CLI11)
set_target_properties(fitcorr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS fitcorr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
