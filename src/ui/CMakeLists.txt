# wm_ui: the workbench. The only module that sees widgets and VTK.
#   app/     the main window, its menus, reactions, controls bound to operations
#   models/  what the views share: layers, the selection, the current net, background jobs
#   views/   the 3D view (VTK in a QOpenGLWidget), its scene, the parameter domain
#   panels/  the docks
find_package(Qt6 REQUIRED COMPONENTS Concurrent Charts)
wm_add_library(wm_ui
  SOURCES
    app/main_window.cpp
    app/operation_control.cpp
    app/reactions.cpp
    models/autosave.cpp
    models/background_job.cpp
    models/current_net.cpp
    models/layer_model.cpp
    models/selection_model.cpp
    panels/analysis_panel.cpp
    panels/compare_panel.cpp
    panels/form_grid.cpp
    panels/seed_explorer_panel.cpp
    panels/net_choice.cpp
    panels/phase_one_panel.cpp
    panels/settings_panel.cpp
    panels/solver_panel.cpp
    panels/tools_panel.cpp
    views/design_scene.cpp
    views/param_domain_view.cpp
    views/vtk_view.cpp
  PUBLIC_DEPS wm_operations wm_report Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Charts ${VTK_LIBRARIES})
# Help › User guide finds docs/ in the source tree of a build that is not installed.
target_compile_definitions(wm_ui PRIVATE WM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# VTK's object factories (OpenGL2 rendering, FreeType text) must be registered.
vtk_module_autoinit(TARGETS wm_ui MODULES ${VTK_LIBRARIES})
