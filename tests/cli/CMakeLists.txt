# The command line as users and scripts meet it (cli_test.cpp) and against its contract,
# docs/spec/cli.md (contract_test.cpp). Both run the built executable.
skyrender_add_gtest(cli_tests SOURCES cli_test.cpp LIBS sr_common)
add_dependencies(cli_tests skyrender)
skyrender_add_gtest(cli_contract_tests SOURCES contract_test.cpp LIBS sr_sky)
add_dependencies(cli_contract_tests skyrender)
