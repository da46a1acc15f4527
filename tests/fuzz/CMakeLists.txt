# Fuzz targets (libFuzzer) for every decoder that takes bytes from outside the process: the robot's datagrams, the
# board's CAN frames, the LCM messages the processes subscribe to, their handlers, and the YAML config loaders.
# Built only with clang (libFuzzer is part of clang). Each target gets a ctest case fuzz.<target> that replays its
# corpus (seeds and regression inputs, tests/fuzz/corpus/<target>) and then fuzzes for a bounded number of runs.
# Run longer by hand (see docs/reliability.md):  <build>/tests/fuzz/fuzz_<target> -max_total_time=600 <dir> <corpus>
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(STATUS "tests/fuzz: the compiler is ${CMAKE_CXX_COMPILER_ID}, not clang: no fuzz targets "
                 "(configure with CC=clang CXX=clang++ to build them)")
  return()
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(STATUS "tests/fuzz: the libraries are not coverage-instrumented; the fuzzers only see their own "
                 "branches (add -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link -DCSB_SANITIZE=ON for guided fuzzing)")
endif()

set(CSB_FUZZ_RUNS 20000 CACHE STRING "libFuzzer -runs of each fuzz.* ctest case")
set(CSB_FUZZ_SECONDS 5 CACHE STRING "libFuzzer -max_total_time of each fuzz.* ctest case (upper bound)")
set(fuzz_corpus_root ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(fuzz_work_root ${CMAKE_CURRENT_BINARY_DIR}/work)

# csb_add_fuzz_target(<name> SOURCES <files> LIBS <targets> [DEFINES <defs>] [CORPUS <dir>] [DICT <file>])
# builds fuzz_<name> and registers fuzz.<name>. New inputs the fuzzer finds go to the build tree, never to the
# source tree; crashes are written to <build>/tests/fuzz/artifacts/.
function(csb_add_fuzz_target name)
  cmake_parse_arguments(arg "" "CORPUS;DICT" "SOURCES;LIBS;DEFINES" ${ARGN})
  if(NOT arg_CORPUS)
    set(arg_CORPUS ${name})
  endif()
  set(target fuzz_${name})
  add_executable(${target} ${arg_SOURCES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${arg_LIBS})
  target_compile_definitions(${target} PRIVATE ${arg_DEFINES})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  file(MAKE_DIRECTORY ${fuzz_work_root}/${name} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  set(dict_flag)
  if(arg_DICT)
    set(dict_flag -dict=${CMAKE_CURRENT_SOURCE_DIR}/${arg_DICT})
  endif()
  add_test(NAME fuzz.${name}
           COMMAND ${target} -runs=${CSB_FUZZ_RUNS} -max_total_time=${CSB_FUZZ_SECONDS} -seed=1 ${dict_flag}
                   -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                   ${fuzz_work_root}/${name} ${fuzz_corpus_root}/${arg_CORPUS})
  # halt_on_error: the first sanitizer report fails the case (UBSan otherwise only prints).
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120
                       ENVIRONMENT "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1;ASAN_OPTIONS=detect_leaks=1")
endfunction()

# --- hw_bridge: the robot's UDP protocol, the board's CAN protocol, the supervisor ---
csb_add_fuzz_target(robot_datagram SOURCES fuzz_robot_datagram.cc LIBS csb_hw_bridge
                    DEFINES CSB_HW_BRIDGE_CONFIG="${CSB_HW_BRIDGE_CONFIG}")
csb_add_fuzz_target(cassie_user_in SOURCES fuzz_cassie_user_in.cc LIBS csb_hw_bridge)
csb_add_fuzz_target(sequence_header SOURCES fuzz_sequence_header.cc LIBS csb_hw_bridge)
csb_add_fuzz_target(board_can SOURCES fuzz_board_can.cc LIBS csb_hw_bridge)
csb_add_fuzz_target(datagram_to_json SOURCES fuzz_datagram_to_json.cc LIBS csb_hw_bridge)
csb_add_fuzz_target(json_to_datagram SOURCES fuzz_json_to_datagram.cc LIBS csb_hw_bridge DICT yaml.dict)
csb_add_fuzz_target(safety_supervisor SOURCES fuzz_safety_supervisor.cc LIBS csb_hw_bridge
                    DEFINES CSB_HW_BRIDGE_CONFIG="${CSB_HW_BRIDGE_CONFIG}")
csb_add_fuzz_target(supervisor_config SOURCES fuzz_supervisor_config.cc LIBS csb_hw_bridge DICT yaml.dict)

# --- the LCM messages the processes subscribe to, decoded as their subscriptions do ---
foreach(type robot_output_t motor_command_t board_sensors_t robot_state_t board_state_t operator_command_t
             ground_truth_t process_status_t)
  csb_add_fuzz_target(lcm_${type} SOURCES fuzz_lcm_decode.cc LIBS csb_lcm_util
                      DEFINES CSB_FUZZ_LCM_TYPE=${type} CSB_FUZZ_LCM_HEADER=<csb/${type}.hpp>)
endforeach()

# --- handlers of decoded messages and config loaders of the processes ---
csb_add_fuzz_target(truth_to_states SOURCES fuzz_truth_to_states.cc LIBS csb_estimator_lcm)
csb_add_fuzz_target(estimator_config SOURCES fuzz_estimator_config.cc LIBS csb_estimator DICT yaml.dict)
csb_add_fuzz_target(state_estimator SOURCES fuzz_state_estimator.cc LIBS csb_estimator_cassie csb_estimator_lcm
                    DEFINES CSB_ESTIMATOR_CONFIG="${CSB_ESTIMATOR_CONFIG}"
                            CSB_REDUCED_URDF="${CSB_MODEL_DIR}/cassie_reduced.urdf")
csb_add_fuzz_target(controller_config SOURCES fuzz_controller_config.cc LIBS csb_controller DICT yaml.dict)
csb_add_fuzz_target(controller_safety SOURCES fuzz_controller_safety.cc LIBS csb_controller)
csb_add_fuzz_target(sensor_noise_config SOURCES fuzz_sensor_noise_config.cc LIBS csb_sim_bridge DICT yaml.dict)

# Writes the seed inputs of every corpus (run by hand after a format change: fuzz_make_seeds <corpus root>).
add_executable(fuzz_make_seeds make_seeds.cc)
target_link_libraries(fuzz_make_seeds PRIVATE csb_hw_bridge csb_lcmtypes)
