# The case loader's fuzz harness (docs/fuzzing.md). Every build replays the checked-in corpus
# through it (ctest fuzz_corpus); with -DPDP_FUZZ=ON and clang the harness also links libFuzzer
# (target fuzz_case_loader; scripts/fuzz.sh runs it).
set(pdp_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_executable(fuzz_corpus_replay replay_corpus.cpp fuzz_case_loader.cpp)
target_link_libraries(fuzz_corpus_replay PRIVATE pdp_case_io)
add_dependencies(unit_tests fuzz_corpus_replay)
# The malformed cases of tests/data/bad-cases are replayed too.
add_test(NAME fuzz_corpus COMMAND fuzz_corpus_replay ${pdp_corpus} ${PROJECT_SOURCE_DIR}/tests/data/bad-cases)
set_tests_properties(fuzz_corpus PROPERTIES LABELS unit TIMEOUT 120)

if(PDP_FUZZ)
  add_executable(fuzz_case_loader fuzz_case_loader.cpp)
  target_link_libraries(fuzz_case_loader PRIVATE pdp_case_io)
  target_link_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer)
endif()
