# Runs a command and checks its exit code and output. Used by cli.cmake:
#
#   cmake -P check_exit.cmake CODE STREAM REGEX... -- COMMAND [ARG...]
#
# Passes only if COMMAND exits with exactly CODE (a signal or a sanitizer report is a failure),
# and every REGEX (CMake regular expression) matches STREAM: stdout, stderr or both. Prints
# the command and its whole output on failure. Arguments must not contain ";" (CMake lists).
cmake_minimum_required(VERSION 3.25)

# CMAKE_ARGV0 = cmake, 1 = -P, 2 = this script, 3... = ours.
set(expected "")
set(stream "")
set(regexes "")
set(command "")
set(in_command FALSE)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE 3 ${last})
  set(arg "${CMAKE_ARGV${i}}")
  if(in_command)
    list(APPEND command "${arg}")
  elseif(arg STREQUAL "--")
    set(in_command TRUE)
  elseif(i EQUAL 3)
    set(expected "${arg}")
  elseif(i EQUAL 4)
    set(stream "${arg}")
  else()
    list(APPEND regexes "${arg}")
  endif()
endforeach()
if(NOT expected MATCHES "^[0-9]+$" OR NOT stream MATCHES "^(stdout|stderr|both)$" OR NOT command)
  message(FATAL_ERROR "usage: cmake -P check_exit.cmake CODE stdout|stderr|both REGEX... -- COMMAND...")
endif()

execute_process(COMMAND ${command}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)

list(JOIN command " " shown)
set(problems "")
if(NOT "${code}" STREQUAL "${expected}")
  list(APPEND problems "exit code '${code}', expected ${expected}")
endif()
foreach(bad "AddressSanitizer" "LeakSanitizer" "UndefinedBehaviorSanitizer" "runtime error:"
            "terminate called" "Segmentation fault" "core dumped")
  string(FIND "${out}${err}" "${bad}" at)
  if(NOT at EQUAL -1)
    list(APPEND problems "output contains '${bad}' (crash or sanitizer report)")
  endif()
endforeach()
if(stream STREQUAL "stdout")
  set(text "${out}")
elseif(stream STREQUAL "stderr")
  set(text "${err}")
else()
  set(text "${out}${err}")
endif()
foreach(re IN LISTS regexes)
  if(NOT text MATCHES "${re}")
    list(APPEND problems "${stream} does not match '${re}'")
  endif()
endforeach()

if(problems)
  list(JOIN problems "\n  " listed)
  message("command: ${shown}\nexit code: ${code}\n--- stdout ---\n${out}--- stderr ---\n${err}--------------")
  message(FATAL_ERROR "check failed:\n  ${listed}")
endif()
message("ok: ${shown} -> exit ${code}")
