# lcm_record: the stack's channels recorded into an lcm-logger log, subscribed by name (no first messages lost
# over mpudpm). tools/replay records with it.
add_executable(lcm_record main.cc)
target_link_libraries(lcm_record PRIVATE csb_lcm_util csb_common CLI11::CLI11)
install(TARGETS lcm_record RUNTIME DESTINATION bin)
