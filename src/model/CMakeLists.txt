# wm_model: data (guide, net, curves), the undoable document and its commands,
# project files. Qt Core/Gui only (QUndoStack lives in QtGui); no widgets, no VTK.
wm_add_library(wm_model
  SOURCES
    chebyshev_net.cpp
    curve_tools.cpp
    distance_field.cpp
    guide_bvh.cpp
    guide_queries.cpp
    integration.cpp
    net_edits.cpp
    net_selection.cpp
    weight_brush.cpp
    triangle_hash.cpp
    commands.cpp
    design_tools.cpp
    document_actions.cpp
    recipe.cpp
    document.cpp
    example_guides.cpp
    guide_curve.cpp
    guide_surface.cpp
    mesh_io.cpp
    project_file.cpp
    self_intersections.cpp
  PUBLIC_DEPS Eigen3::Eigen OpenMeshCore Qt6::Core Qt6::Gui)
target_compile_definitions(wm_model PUBLIC _USE_MATH_DEFINES)
find_package(OpenMP REQUIRED)
target_link_libraries(wm_model PUBLIC OpenMP::OpenMP_CXX)
