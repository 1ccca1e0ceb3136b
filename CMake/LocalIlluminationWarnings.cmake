# Warnings are errors on the project's own code.
set(LOCALILLUMINATION_WARNING_FLAGS -Wall -Wextra -Werror)

function(localillumination_warnings target)
  target_compile_options(${target} PRIVATE ${LOCALILLUMINATION_WARNING_FLAGS})
endfunction()
