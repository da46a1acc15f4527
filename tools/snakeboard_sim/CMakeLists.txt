# snakeboard_sim: the simplified snakeboard model run from the command line, to CSV and plots.

# Flag parsing, CSV and plot helpers of the tool: a library so tests can check them.
add_library(csb_snakeboard_sim_support sim_flags.cc csv_writer.cc plot_runner.cc)
target_include_directories(csb_snakeboard_sim_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_snakeboard_sim_support PUBLIC csb_snakeboard)

# The plot needs a Python with matplotlib; Debian's /usr/bin/python3 has it, a pyenv python3 may not.
set(CSB_PLOT_SCRIPT ${PROJECT_SOURCE_DIR}/tools/figures/make_snakeboard_figures.py)
if(NOT CSB_PLOT_PYTHON)
  set(CSB_PLOT_PYTHON python3)
  foreach(candidate /usr/bin/python3 python3)
    execute_process(COMMAND ${candidate} -c "import matplotlib" RESULT_VARIABLE missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(missing EQUAL 0)
      set(CSB_PLOT_PYTHON ${candidate})
      break()
    endif()
  endforeach()
  set(CSB_PLOT_PYTHON ${CSB_PLOT_PYTHON} CACHE STRING "Python interpreter with matplotlib for snakeboard plots")
endif()

add_executable(snakeboard_sim main.cc)
target_link_libraries(snakeboard_sim PRIVATE csb_snakeboard_sim_support CLI11::CLI11)
target_compile_definitions(snakeboard_sim PRIVATE
  CSB_PLOT_PYTHON="${CSB_PLOT_PYTHON}"
  CSB_PLOT_SCRIPT="${CSB_PLOT_SCRIPT}")
install(TARGETS snakeboard_sim RUNTIME DESTINATION bin)
