# btcheck's modules, in dependency order, and what each may use. This table is the one
# statement of the layering (docs/architecture.md explains it):
#   - every module is a static library, btcheck_<module>, built from src/<module>/, whose public
#     headers are include/btcheck/<module>/;
#   - a module compiles against an include tree that holds its own headers and those of the
#     modules it may use (the modules it names and, through them, theirs), and nothing else, so
#     an upward or sideways include fails to build with "No such file or directory";
#   - cmake/check_layering.cmake (the `layering` test) checks every #include in src/ and
#     include/ against the same table, headers that no source happens to include as well.
# A module named later may use one named earlier, never the reverse.
set(BTCHECK_MODULES diagnostics json domain tree sim plan verify codebt report check score)

set(BTCHECK_MODULE_USES_diagnostics "")
set(BTCHECK_MODULE_USES_json diagnostics)  # the located JSON parser (src/json only)
set(BTCHECK_MODULE_USES_domain json)
set(BTCHECK_MODULE_USES_tree diagnostics)
set(BTCHECK_MODULE_USES_sim domain tree)
set(BTCHECK_MODULE_USES_plan sim)  # the planner over the grounded model
set(BTCHECK_MODULE_USES_verify sim)
set(BTCHECK_MODULE_USES_codebt sim)
set(BTCHECK_MODULE_USES_report sim)
set(BTCHECK_MODULE_USES_check plan verify codebt report)  # the pipeline facade
set(BTCHECK_MODULE_USES_score check)

# Every module `module` may use, directly or through others, into `out` (without itself).
function(btcheck_module_closure module out)
  set(seen "")
  set(pending ${BTCHECK_MODULE_USES_${module}})
  while(pending)
    list(POP_FRONT pending next)
    if(NOT next IN_LIST seen)
      list(APPEND seen ${next})
      list(APPEND pending ${BTCHECK_MODULE_USES_${next}})
    endif()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()
