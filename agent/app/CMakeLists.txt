# duloc-agent: the vehicle's localization program.
add_executable(duloc-agent main.cpp)
target_link_libraries(duloc-agent PRIVATE duloc_agent_runtime duloc_bag duloc_trajectory_io CLI11::CLI11
                                          nlohmann_json::nlohmann_json)
duloc_target_defaults(duloc-agent)
