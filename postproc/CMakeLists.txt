add_library(fitcorr_report STATIC report.cpp replicas.cpp svg.cpp import_text.cpp)
target_include_directories(fitcorr_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fitcorr_report PUBLIC chutecorr_core nlohmann_json::nlohmann_json)

add_executable(fitcorr fitcorr_main.cpp)
target_link_libraries(fitcorr PRIVATE fitcorr_report CLI11::CLI11)
set_target_properties(fitcorr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS fitcorr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
