# Tests that the build itself enforces the stage order: a probe compiled with stage S's include
# folder must fail to find a header of a stage S does not declare, and must compile when the
# header belongs to a stage S declares (so the refusals are not failures of some other kind).
function(ov9d_layering_probe stage header expect)
  string(MAKE_C_IDENTIFIER "${stage}_includes_${header}" id)
  set(source ${CMAKE_BINARY_DIR}/layering_probes/${id}.cpp)
  file(WRITE ${source} "#include \"ov9d/${header}\"\nint layering_probe_${id}() { return 0; }\n")
  add_library(probe_${id} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(probe_${id} PRIVATE ov9d_${stage})
  set(test layering.${stage}_${expect}_${header})
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target probe_${id})
  # Builds in the same tree: one at a time.
  set_tests_properties(${test} PROPERTIES RESOURCE_LOCK ov9d_build_tree)
  if(expect STREQUAL "refuses")
    set_tests_properties(${test} PROPERTIES PASS_REGULAR_EXPRESSION
                         "ov9d/${header}: No such file or directory")
  endif()
endfunction()

ov9d_layering_probe(render generate/single_dataset.h refuses)
ov9d_layering_probe(render scene/single_view.h refuses)
ov9d_layering_probe(render symmetry/annotation_file.h refuses)
ov9d_layering_probe(eval estimate/nocs_fit.h refuses)
ov9d_layering_probe(check render/shape_bvh.h refuses)
ov9d_layering_probe(io mesh/mesh.h refuses)
ov9d_layering_probe(core io/bop_json.h refuses)
ov9d_layering_probe(render physics/settle.h refuses)
ov9d_layering_probe(physics render/frame_render.h refuses)
ov9d_layering_probe(render mesh/mesh.h accepts)
ov9d_layering_probe(generate render/frame_render.h accepts)
ov9d_layering_probe(generate physics/settle.h accepts)
ov9d_layering_probe(eval io/predictions.h accepts)
ov9d_layering_probe(shard render/frame_render.h refuses)
ov9d_layering_probe(shard check/finding.h accepts)
