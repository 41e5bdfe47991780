# SPDX-License-Identifier: GPL-3.0-or-later
# Keeps the newest LIMIT files of the fuzz corpus CORPUS and deletes the others (newest by
# modification time, then by name, so the choice does not depend on the file system's order).
# libFuzzer replays its whole corpus before it fuzzes, whatever its time or run limits, at
# about 5 inputs a second in the fuzzing build: the 741 inputs that local runs of Core.Fuzz
# grew took 150 s, the newest 50 of them 8 s. Usage: cmake -DCORPUS=dir -DLIMIT=n -P
# cap_corpus.cmake
file(GLOB inputs LIST_DIRECTORIES false "${CORPUS}/*")
list(LENGTH inputs count)
if (count LESS_EQUAL LIMIT)
  return()
endif ()
set(dated)
foreach (input IN LISTS inputs)
  file(TIMESTAMP "${input}" seconds "%s" UTC)
  string(LENGTH "${seconds}" digits)
  math(EXPR padding "12 - ${digits}")
  string(REPEAT "0" ${padding} zeros)
  list(APPEND dated "${zeros}${seconds}|${input}")
endforeach ()
list(SORT dated ORDER DESCENDING)
list(SUBLIST dated ${LIMIT} -1 surplus)
foreach (entry IN LISTS surplus)
  string(REGEX REPLACE "^[0-9]+\\|" "" input "${entry}")
  file(REMOVE "${input}")
endforeach ()
math(EXPR removed "${count} - ${LIMIT}")
message(STATUS "fuzz corpus ${CORPUS}: kept the newest ${LIMIT} of ${count} inputs, removed ${removed}")
