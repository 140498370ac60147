# wm_ui: views and panels. The only module that sees widgets and VTK.
find_package(Qt6 REQUIRED COMPONENTS Concurrent Charts)
wm_add_library(wm_ui
  SOURCES
    analysis_panel.cpp
    background_job.cpp
    compare_panel.cpp
    current_net.cpp
    design_scene.cpp
    layer_model.cpp
    main_window.cpp
    net_choice.cpp
    operation_control.cpp
    param_domain_view.cpp
    phase_one_panel.cpp
    reactions.cpp
    selection_model.cpp
    tools_panel.cpp
    settings_panel.cpp
    solver_panel.cpp
    vtk_view.cpp
  PUBLIC_DEPS wm_operations wm_report Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Charts ${VTK_LIBRARIES})
# VTK's object factories (OpenGL2 rendering, FreeType text) must be registered.
vtk_module_autoinit(TARGETS wm_ui MODULES ${VTK_LIBRARIES})
