# cmake -DINPUT=file -DOUTPUT=file.cpp -DNAMESPACE=ns -DSYMBOL=name -P EmbedText.cmake
# Writes a C++ source defining `extern const char* const ns::name` as the text of INPUT (a raw
# string literal, so the text is kept byte for byte).
file(READ "${INPUT}" TEXT)
string(FIND "${TEXT}" ")TAUTEMBED\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )TAUTEMBED\"")
endif()
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT} by cmake/EmbedText.cmake; do not edit.\nnamespace ${NAMESPACE} {\nextern const char* const ${SYMBOL};\nconst char* const ${SYMBOL} = R\"TAUTEMBED(${TEXT})TAUTEMBED\";\n}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
