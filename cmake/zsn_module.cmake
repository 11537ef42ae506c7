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

# Swappable parts by name (core/registry.h). A registry's module declares
# its kind once:
#   zsn_part_kind(<kind> TARGET <target> NAMESPACE <ns> REGISTRY <type> HEADER <header> BUILTINS <function>)
# and each part is one line in its folder's CMakeLists:
#   zsn_part(<kind> <source> <function>)
# which compiles <source> into the kind's target; <source> defines
# `void <function>(<type>&)`. At the end of the kind's directory the build
# writes <function BUILTINS>(<type>&), calling every part's function in the
# order of those lines, into a generated source of the target: an explicit
# list of calls, so nothing depends on static initialisation or is dropped by
# the linker. Parts of a kind are declared in the kind's directory.
function(zsn_part_kind kind)
  cmake_parse_arguments(K "" "TARGET;NAMESPACE;REGISTRY;HEADER;BUILTINS" "" ${ARGN})
  foreach(key TARGET NAMESPACE REGISTRY HEADER BUILTINS)
    if(NOT K_${key})
      message(FATAL_ERROR "zsn_part_kind(${kind}): ${key} is required")
    endif()
    set_property(GLOBAL PROPERTY ZSN_PART_${kind}_${key} "${K_${key}}")
  endforeach()
  set_property(GLOBAL PROPERTY ZSN_PART_${kind}_FUNCTIONS "")
  # The deferred call's arguments are read when it runs: bind the kind now.
  cmake_language(EVAL CODE "cmake_language(DEFER CALL zsn_write_parts [[${kind}]])")
endfunction()

function(zsn_part kind source function)
  get_property(target GLOBAL PROPERTY ZSN_PART_${kind}_TARGET)
  if(NOT target)
    message(FATAL_ERROR "zsn_part(${kind} ${source}): no zsn_part_kind(${kind}) before it")
  endif()
  target_sources(${target} PRIVATE ${source})
  set_property(GLOBAL APPEND PROPERTY ZSN_PART_${kind}_FUNCTIONS ${function})
endfunction()

function(zsn_write_parts kind)
  foreach(key TARGET NAMESPACE REGISTRY HEADER BUILTINS FUNCTIONS)
    get_property(${key} GLOBAL PROPERTY ZSN_PART_${kind}_${key})
  endforeach()
  set(declarations "")
  set(calls "")
  foreach(f IN LISTS FUNCTIONS)
    string(APPEND declarations "void ${f}(${REGISTRY}& registry);\n")
    string(APPEND calls "  ${f}(registry);\n")
  endforeach()
  set(out ${CMAKE_BINARY_DIR}/generated/parts_${kind}.cc)
  file(CONFIGURE OUTPUT ${out} CONTENT
"// Written by zsn_part (cmake/zsn_module.cmake) from the zsn_part(${kind} ...) lines: do not edit.
#include \"${HEADER}\"

namespace ${NAMESPACE} {

${declarations}
void ${BUILTINS}(${REGISTRY}& registry) {
  (void)registry;
${calls}}

}  // namespace ${NAMESPACE}
")
  target_sources(${TARGET} PRIVATE ${out})
endfunction()
