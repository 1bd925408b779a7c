# The malformed-input corpus: make_corpus.py (python3, standard library only) writes the cases
# into the build tree, and run_corpus.sh renders each with the bumpview command, checking the exit
# code, the message and the files left behind. One ctest test; it needs no shared assets.
add_test(NAME corpus.malformed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.sh $<TARGET_FILE:bumpview>
                 ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(corpus.malformed PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                                                 TIMEOUT 900)
