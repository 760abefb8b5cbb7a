# Runs BIN with ARGS (separated by |, since ; would split the ctest command) and checks its exit code (EXPECT_CODE) and, optionally, that its standard
# output matches EXPECT_OUT and its standard error matches EXPECT_ERR (regular expressions).
string(REPLACE "|" ";" ARG_LIST "${ARGS}")
execute_process(COMMAND ${BIN} ${ARG_LIST} RESULT_VARIABLE code OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT code EQUAL EXPECT_CODE)
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT_OUT AND NOT out MATCHES "${EXPECT_OUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_OUT}':\n${out}")
endif()
if(DEFINED EXPECT_ERR AND NOT err MATCHES "${EXPECT_ERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_ERR}':\n${err}")
endif()
