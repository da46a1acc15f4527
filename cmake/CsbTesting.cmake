# csb_add_gtest(): one GoogleTest executable and its ctest cases.
#
# csb_add_gtest(<target> SOURCES <files...> [LIBS <targets...>] [DEFINES <definitions...>] [INCLUDES <dirs...>]
#               [DEPENDS <targets...>] [PREFIX <ctest name prefix>] [NETNS] [RUNNER <command...>]
#               [FILTER_PREFIX <gtest filter prefix>] [CASES <names...>] [NAME <ctest name>]
#               [PROPERTIES <ctest properties...>])
#
# Builds <target> from SOURCES linked with LIBS and GTest::gtest_main, then registers its cases in one of three
# ways:
#  - neither CASES nor NAME: every test the executable lists, named <PREFIX><Suite>.<Test>;
#  - CASES: one ctest case per name, <PREFIX><name>, running --gtest_filter=<FILTER_PREFIX><name>;
#  - NAME: one ctest case <NAME> running the whole executable.
# NETNS runs each case in a private network namespace (tests/run_in_netns.sh); RUNNER goes between the namespace
# and the executable (a real-time or display wrapper). PROPERTIES are set on every case it registers (TIMEOUT,
# LABELS, RUN_SERIAL, ...). More cases of the same executable: csb_add_gtest_cases().
include(GoogleTest)

# Every ctest case has a TIMEOUT, so that a hang fails in its own name instead of holding the suite: cases
# registered here without one get CSB_UNIT_TEST_TIMEOUT (unit tests run in well under a second, the slowest in
# about 5 s on a loaded 2-core machine); integration cases give their own, a few times their measured length.
# The ctest case meta.EveryCaseHasATimeout (tests/check_test_timeouts.py) fails when one has none.
set(CSB_UNIT_TEST_TIMEOUT 30)

# Appends TIMEOUT <CSB_UNIT_TEST_TIMEOUT * CSB_TEST_TIME_SCALE> to the property list `var` unless it has one.
function(csb_default_timeout var)
  set(properties ${${var}})
  list(FIND properties TIMEOUT has_timeout)
  if(has_timeout EQUAL -1)
    math(EXPR timeout "${CSB_UNIT_TEST_TIMEOUT} * ${CSB_TEST_TIME_SCALE}")
    list(APPEND properties TIMEOUT ${timeout})
  endif()
  set(${var} ${properties} PARENT_SCOPE)
endfunction()

# Runs a command in a private network namespace with multicast on loopback. Usage: COMMAND ${CSB_NETNS} <cmd>...
set(CSB_NETNS ${PROJECT_SOURCE_DIR}/tests/run_in_netns.sh CACHE INTERNAL "private network namespace runner")

function(csb_add_gtest target)
  cmake_parse_arguments(arg "NETNS" "PREFIX;FILTER_PREFIX;NAME"
                        "SOURCES;LIBS;DEFINES;INCLUDES;DEPENDS;RUNNER;CASES;PROPERTIES" ${ARGN})
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "csb_add_gtest(${target}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "csb_add_gtest(${target}): no SOURCES")
  endif()
  add_executable(${target} ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE ${arg_LIBS} GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # temp_path.h and the like
  if(arg_DEFINES)
    target_compile_definitions(${target} PRIVATE ${arg_DEFINES})
  endif()
  if(arg_INCLUDES)
    target_include_directories(${target} PRIVATE ${arg_INCLUDES})
  endif()
  if(arg_DEPENDS)
    add_dependencies(${target} ${arg_DEPENDS})
  endif()
  set(netns)
  if(arg_NETNS)
    set(netns NETNS)
  endif()
  if(arg_CASES OR arg_NAME)
    csb_add_gtest_cases(${target} ${netns} PREFIX "${arg_PREFIX}" FILTER_PREFIX "${arg_FILTER_PREFIX}"
                        NAME "${arg_NAME}" CASES ${arg_CASES} RUNNER ${arg_RUNNER} PROPERTIES ${arg_PROPERTIES})
    return()
  endif()
  if(arg_RUNNER)
    message(FATAL_ERROR "csb_add_gtest(${target}): RUNNER needs CASES or NAME")
  endif()
  if(arg_NETNS)
    # The discovery runs the executable too: it lists its tests inside a namespace like the one it runs in.
    set_target_properties(${target} PROPERTIES CROSSCOMPILING_EMULATOR ${CSB_NETNS})
  endif()
  set(case_properties ${arg_PROPERTIES})
  csb_default_timeout(case_properties)
  set(properties PROPERTIES ${case_properties})
  gtest_discover_tests(${target} TEST_PREFIX "${arg_PREFIX}" DISCOVERY_TIMEOUT 30 ${properties})
endfunction()

# csb_add_gtest_cases(<target> [PREFIX <p>] [FILTER_PREFIX <f>] [CASES <names...>] [NAME <ctest name>] [NETNS]
#                     [RUNNER <command...>] [PROPERTIES <ctest properties...>])
# Registers ctest cases of an executable csb_add_gtest() built, as csb_add_gtest() does with CASES or NAME.
function(csb_add_gtest_cases target)
  cmake_parse_arguments(arg "NETNS" "PREFIX;FILTER_PREFIX;NAME" "CASES;RUNNER;PROPERTIES" ${ARGN})
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "csb_add_gtest_cases(${target}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if((arg_CASES AND arg_NAME) OR (NOT arg_CASES AND NOT arg_NAME))
    message(FATAL_ERROR "csb_add_gtest_cases(${target}): give either CASES or NAME")
  endif()
  set(command ${arg_RUNNER} $<TARGET_FILE:${target}>)
  if(arg_NETNS)
    set(command ${CSB_NETNS} ${command})
  endif()
  set(names)
  if(arg_NAME)
    add_test(NAME ${arg_NAME} COMMAND ${command})
    list(APPEND names ${arg_NAME})
  endif()
  foreach(case ${arg_CASES})
    add_test(NAME ${arg_PREFIX}${case} COMMAND ${command} --gtest_filter=${arg_FILTER_PREFIX}${case})
    list(APPEND names ${arg_PREFIX}${case})
  endforeach()
  set(case_properties ${arg_PROPERTIES})
  csb_default_timeout(case_properties)
  set_tests_properties(${names} PROPERTIES ${case_properties})
endfunction()
