add_executable(fitcorr fitcorr_main.cpp)
target_link_libraries(fitcorr PRIVATE chutecorr_core CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(fitcorr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS fitcorr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
