# libFuzzer targets, one per kind of untrusted input (the fuzz preset; run by
# scripts/fuzz.sh, seeds in tests/fuzz/corpus/<target>/). Each target feeds
# the bytes to the same reader the workbench uses and accepts any
# WireMeshError as an answer: a crash, a sanitizer report, a hang past the
# per-input timeout or memory past the limit is a finding.
function(wm_add_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

wm_add_fuzz_target(fuzz_mesh fuzz_mesh.cpp wm_io)
wm_add_fuzz_target(fuzz_project fuzz_project.cpp wm_document)
wm_add_fuzz_target(fuzz_recipe fuzz_recipe.cpp wm_operations)
wm_add_fuzz_target(fuzz_sweep fuzz_sweep.cpp wm_operations)
