# zsn_module(NAME <top>_<module> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# Defines the static library zsn_<top>_<module> with the alias zsn::<top>::<module>,
# compiled warning-clean with -Wall -Wextra and includes rooted at the repository root.
function(zsn_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target zsn_${M_NAME})
  add_library(${target} STATIC ${M_SOURCES})
  string(REPLACE "_" "::" alias_tail ${M_NAME})
  # Only the first underscore separates <top> from <module>.
  string(FIND ${M_NAME} "_" sep)
  string(SUBSTRING ${M_NAME} 0 ${sep} top)
  math(EXPR rest_start "${sep} + 1")
  string(SUBSTRING ${M_NAME} ${rest_start} -1 module)
  add_library(zsn::${top}::${module} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${ZSN_SOURCE_ROOT})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_link_libraries(${target} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
endfunction()

# zsn_test(NAME <name> SOURCES ... DEPS ... [LABELS ...])
# One GoogleTest executable registered with ctest, labelled unit by default.
function(zsn_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_compile_options(${T_NAME} PRIVATE -Wall -Wextra)
  target_include_directories(${T_NAME} PRIVATE ${ZSN_SOURCE_ROOT})
  target_link_libraries(${T_NAME} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  gtest_discover_tests(${T_NAME}
    WORKING_DIRECTORY ${ZSN_SOURCE_ROOT}
    PROPERTIES LABELS "${T_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()
