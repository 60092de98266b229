# The wire contract for third parties: fleet.idl through plain fastddsgen (its own output, not
# duloc_fleet_msgs, no -typeros2), a subscriber linking only Fast DDS and that code, and a test
# that runs it beside a real duloc-agent.
find_program(WIRE_CONTRACT_FASTDDSGEN fastddsgen REQUIRED)
set(wire_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(wire_idl ${PROJECT_SOURCE_DIR}/wire/idl/duloc/fleet.idl)
file(MAKE_DIRECTORY ${wire_gen})
add_custom_command(
  OUTPUT ${wire_gen}/fleet.cxx ${wire_gen}/fleet.h ${wire_gen}/fleetPubSubTypes.cxx
         ${wire_gen}/fleetPubSubTypes.h
  COMMAND ${WIRE_CONTRACT_FASTDDSGEN} -replace -d ${wire_gen} ${wire_idl}
  DEPENDS ${wire_idl}
  COMMENT "fastddsgen fleet.idl (third-party view)"
  VERBATIM)
add_executable(wire_contract_subscriber wire_contract_subscriber.cpp ${wire_gen}/fleet.cxx
                                        ${wire_gen}/fleetPubSubTypes.cxx)
target_include_directories(wire_contract_subscriber SYSTEM PRIVATE ${wire_gen})
target_link_libraries(wire_contract_subscriber PRIVATE fastrtps fastcdr)
target_compile_features(wire_contract_subscriber PRIVATE cxx_std_11)
target_compile_options(wire_contract_subscriber PRIVATE -w)

duloc_add_test(test_wire_contract SOURCES test_wire_contract.cpp
               LIBS duloc_map_service_test_support
               LABELS process)
target_compile_definitions(test_wire_contract PRIVATE
  WIRE_CONTRACT_SUBSCRIBER_BIN="$<TARGET_FILE:wire_contract_subscriber>"
  DULOC_AGENT_DDS_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  DULOC_AGENT_DDS_FIXTURE="${CMAKE_BINARY_DIR}/tests/wire/yard_fixture"
  DULOC_AGENT_DDS_FIXTURE_SCRIPT="${PROJECT_SOURCE_DIR}/tests/wire/make_yard_fixture.sh")
add_dependencies(test_wire_contract wire_contract_subscriber duloc-agent duloc-sim
                 duloc-mapbuild duloc-tiler)
