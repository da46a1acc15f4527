# Tests of the user-facing tools (tools/plot, log2csv, lcm-spy, replay, identify, sweep, render and their Python
# package); every test is named tools.*. The scripts run on Debian's interpreter, which carries numpy and matplotlib.

# The snakeboard parameters' YAML section written by tools/identify.
csb_add_gtest(tools_parameters_yaml_tests SOURCES test_parameters_yaml.cc LIBS csb_snakeboard_yaml PREFIX tools.)

# Scenario spec files (tools/scenario/specs/) and their parser.
csb_add_gtest(tools_scenario_spec_file_tests SOURCES test_scenario_spec_file.cc LIBS csb_scenario
  DEFINES CSB_SPEC_DIR="${PROJECT_SOURCE_DIR}/tools/scenario/specs" PREFIX tools.)

find_program(CSB_TOOLS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

set(tools_test_env
  CSB_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  CSB_BUILD_DIR=${PROJECT_BINARY_DIR}
  PYTHONDONTWRITEBYTECODE=1)

# csb_tools_test(<ctest name> <unittest selector> [NETNS]): NETNS runs it in a private network namespace (LCM).
function(csb_tools_test name selector)
  cmake_parse_arguments(arg "NETNS" "" "" ${ARGN})
  set(command ${CSB_TOOLS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_tool_test.py ${selector})
  if(arg_NETNS)
    set(command ${CSB_NETNS} ${command})
  endif()
  add_test(NAME ${name} COMMAND ${command} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  math(EXPR timeout "120 * ${CSB_TEST_TIME_SCALE}")
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${tools_test_env}" SKIP_RETURN_CODE 77 TIMEOUT ${timeout})
endfunction()

csb_tools_test(tools.lcm_log test_lcm_log)
csb_tools_test(tools.channels test_channels)
csb_tools_test(tools.log2csv test_log2csv)
csb_tools_test(tools.plot test_plot)
csb_tools_test(tools.run_summary test_run_summary)
csb_tools_test(tools.lcm_spy test_lcm_spy NETNS)
csb_tools_test(tools.replay.filter test_replay.ReplayFilterTest NETNS)
csb_tools_test(tools.replay.processes test_replay.ReplayProcessesTest NETNS)
csb_tools_test(tools.replay.loss test_replay.ReplayLossCountTest)
csb_tools_test(tools.identify test_identify)
csb_tools_test(tools.identify.coast test_identify_coast.CoastOfASyntheticLogTest)
csb_tools_test(tools.identify.coast_simulated test_identify_coast.CoastOfTheSimulationTest NETNS)
csb_tools_test(tools.sweep test_sweep NETNS)
# A single-node Slurm of its own (ports, munge socket, state in a temporary directory); each run of the sweep goes
# into its own network namespace, so the test itself is not in one (the daemons talk over 127.0.0.1).
csb_tools_test(tools.sweep_slurm "test_sweep_slurm.SweepThroughSlurmTest.test_the_sweep_went_through_an_array_job_of_four_tasks;test_sweep_slurm.SweepThroughSlurmTest.test_every_run_completed_upright")
csb_tools_test(tools.sweep_slurm.TablesMatchALocalRun
               test_sweep_slurm.SweepThroughSlurmTest.test_tables_match_a_local_run_of_the_same_runs)
# A 2-draw randomized campaign through the same single-node Slurm, its campaign.json against a local run's (~30 s).
csb_tools_test(tools.sweep_slurm.Campaign test_campaign_slurm)
set_tests_properties(tools.sweep_slurm tools.sweep_slurm.TablesMatchALocalRun tools.sweep_slurm.Campaign
                     PROPERTIES RUN_SERIAL TRUE)
# The tables of the Slurm sweep and of the local sweep match because lockstep runs are bit-identical run to run
# (docs/realtime.md, "Lockstep determinism").
csb_tools_test(tools.render test_render NETNS)
# The scenarios' bounds table (tools/scenario/bounds.yaml) as the campaigns read it.
csb_tools_test(tools.bounds test_bounds)
# Randomized campaigns (tools/sweep --randomize): a 6-draw campaign of 2 s velocity runs, two at a time (~40 s).
csb_tools_test(tools.campaign test_campaign NETNS)
# Which failures were the drive gait's thrust limit, judged on made-up report directories (~1 s).
csb_tools_test(tools.campaign.limits test_campaign_limits)

# The feedback loops exercised (the specs of tools/scenario/specs/loops/, judged by tools/scenario/bounds.yaml):
# started off the reference and disturbed, with the shipped gains (one 15 s run each), and the mutation check: the
# controller config with each loop's gains zeroed in turn fails a case, named in the output (five runs, ~2 min).
foreach(case OffReference OffSpeed ShoveOnPath YawPush LowFrictionPatch)
  csb_tools_test(system.loops.${case} test_loops.${case} NETNS)
endforeach()
csb_tools_test(system.loops.MutationCheck test_loops.MutationCheck NETNS)
math(EXPR mutation_timeout "600 * ${CSB_TEST_TIME_SCALE}")
set_tests_properties(system.loops.MutationCheck PROPERTIES TIMEOUT ${mutation_timeout})

# tools/lcm_relay: the stack's mpudpm traffic republished on udpm for Java's lcm-spy.
csb_add_gtest(tools_lcm_relay_tests SOURCES test_lcm_relay.cc LIBS csb_lcm_relay csb_lcm_util csb_common NETNS
  PREFIX tools.)

# tools/identify --coast: the coast-down fit on trajectories with known losses.
csb_add_gtest(tools_coast_fit_tests SOURCES test_coast_fit.cc LIBS csb_identify PREFIX tools.)
