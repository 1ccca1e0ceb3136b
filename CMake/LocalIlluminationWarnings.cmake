# Warnings are errors on the project's own code.
set(LOCALILLUMINATION_WARNING_FLAGS -Wall -Wextra -Werror)

function(localillumination_warnings target)
  target_compile_options(${target} PRIVATE ${LOCALILLUMINATION_WARNING_FLAGS})
endfunction()

# AddressSanitizer + UndefinedBehaviorSanitizer on the project's own code
# (VTK and ParaView stay uninstrumented), every finding fatal.
if(LOCALILLUMINATION_SANITIZE)
  set(_li_sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${_li_sanitize})
  add_link_options(-fsanitize=address,undefined)
endif()
# Coverage instrumentation for libFuzzer on the project's own code.
if(LOCALILLUMINATION_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
