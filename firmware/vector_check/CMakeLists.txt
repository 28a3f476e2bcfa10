# The target's vector runner, host build (firmware/vector_check/README.md): C89 and stdio only, over
# the committed vectors/ and seeded random cases; its TI build is in ti/ (not run here).
add_executable(vector_check vector_check.c vc_case.c vc_kernels.c)
target_include_directories(vector_check PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(vector_check PRIVATE omninav_kernels)
set_target_properties(vector_check PROPERTIES C_STANDARD 90 C_EXTENSIONS ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
omninav_warnings(vector_check)
target_compile_options(vector_check PRIVATE -Wdeclaration-after-statement)
add_test(NAME VectorCheck.EveryCommittedVectorAndRandomCasesBothForms
         COMMAND vector_check ${PROJECT_SOURCE_DIR}/vectors --random 5000 --seed 12)
add_test(NAME VectorCheck.TiBuildFilesAgreeAndTheirSourcesAreStrictC89
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ti/check_ti_files.sh)
add_test(NAME VectorCheck.ACorruptedExpectedArrayIsCaughtAndNamed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corrupted_vector_fails.sh $<TARGET_FILE:vector_check> ${PROJECT_SOURCE_DIR}/vectors)
set_tests_properties(VectorCheck.EveryCommittedVectorAndRandomCasesBothForms
                     VectorCheck.TiBuildFilesAgreeAndTheirSourcesAreStrictC89
                     VectorCheck.ACorruptedExpectedArrayIsCaughtAndNamed PROPERTIES LABELS vector_check)
