add_executable(kernel_bench kernel_bench.cpp)
target_link_libraries(kernel_bench PRIVATE chutecorr_core)
set_target_properties(kernel_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

add_executable(plot_table plot_table.cpp)
target_link_libraries(plot_table PRIVATE fitcorr_report CLI11::CLI11)
set_target_properties(plot_table PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
