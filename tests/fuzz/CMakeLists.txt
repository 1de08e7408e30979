# Fuzz targets of the parsers (docs/fuzzing.md). With TAUT_FUZZ (clang, `make fuzz`) each is a
# libFuzzer program under ASan and UBSan; otherwise each replays its corpus as a test of
# `make check`, so every input a fuzzing run ever found stays a regression test.
set(TAUT_FUZZ_TARGETS vect tsv json pd dt surface struts checkpoint)
foreach(name IN LISTS TAUT_FUZZ_TARGETS)
  if(TAUT_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME Fuzz.Corpus.${name} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  target_link_libraries(${target} PRIVATE taut)
endforeach()
