# One QtTest executable per module, named after it (tests/<module>/test_<name>.cpp).
# Labels: unit (fast, headless), cli (runs the executables), gui (needs a GL display:
# run under xvfb-run -a), slow.

add_library(wm_test_support INTERFACE)
target_include_directories(wm_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wm_test_support INTERFACE Qt6::Test)
target_compile_definitions(wm_test_support INTERFACE
  WM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  WM_CLI_PATH="$<TARGET_FILE:wiremesh-cli>")

function(wm_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS;ENV" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wm_test_support ${ARG_LIBS})
  wm_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  # ctest -j2 runs two test processes on two cores: OpenMP threads that spin
  # while waiting would starve each other (the unit suite took 53 s instead of 10).
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 300
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;${ARG_ENV}")
endfunction()

wm_add_test(test_mesh_io io/test_mesh_io.cpp LIBS wm_document LABELS unit)
wm_add_test(test_net_export io/test_net_export.cpp LIBS wm_io LABELS unit)
wm_add_test(test_guide_surface core/test_guide_surface.cpp LIBS wm_design LABELS unit)
wm_add_test(test_guide_weights core/test_guide_weights.cpp LIBS wm_core LABELS unit)
wm_add_test(test_atomic_file core/test_atomic_file.cpp LIBS wm_core LABELS unit)
wm_add_test(test_length_unit core/test_length_unit.cpp LIBS wm_document LABELS unit)
wm_add_test(test_chebyshev_net core/test_chebyshev_net.cpp LIBS wm_design LABELS unit)
wm_add_test(test_document document/test_document.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_project_file document/test_project_file.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_guide_bvh spatial/test_guide_bvh.cpp LIBS wm_design wm_io LABELS unit)
wm_add_test(test_curve_tools design/test_curve_tools.cpp LIBS wm_design LABELS unit)
wm_add_test(test_integration design/test_integration.cpp LIBS wm_analysis LABELS unit)
wm_add_test(test_net_edits design/test_net_edits.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_net_selection design/test_net_selection.cpp LIBS wm_design LABELS unit)
wm_add_test(test_weight_brush design/test_weight_brush.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_recipe operations/test_recipe.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_design_tools operations/test_design_tools.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_seed_sweep operations/test_seed_sweep.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_operation_registry operations/test_operation_registry.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_example_guides design/test_example_guides.cpp LIBS wm_design LABELS unit)
wm_add_test(test_flat_pattern fabrication/test_flat_pattern.cpp LIBS wm_fabrication LABELS unit)
wm_add_test(test_pattern_dxf fabrication/test_pattern_dxf.cpp LIBS wm_fabrication LABELS unit)
wm_add_test(test_roll_layout fabrication/test_roll_layout.cpp LIBS wm_fabrication LABELS unit)
target_link_libraries(test_pattern_dxf PRIVATE PkgConfig::DXFLIB)  # dxflib's own reader reads our file back
wm_add_test(test_net_metrics solvers/test_net_metrics.cpp LIBS wm_solvers LABELS unit)
wm_add_test(test_anderson solvers/test_anderson.cpp LIBS wm_solvers LABELS unit)
wm_add_test(test_wire_separation solvers/test_wire_separation.cpp LIBS wm_solvers LABELS unit)
wm_add_test(test_admm_solver solvers/test_admm_solver.cpp LIBS wm_solvers LABELS unit)
wm_add_test(test_dissected_cholesky solvers/test_dissected_cholesky.cpp LIBS wm_solvers LABELS unit)
wm_add_test(test_guide_projection solvers/test_guide_projection.cpp LIBS wm_solvers LABELS unit)
wm_add_test(test_constraint_polish solvers/test_constraint_polish.cpp LIBS wm_solvers LABELS unit)
wm_add_test(test_newton_refinement solvers/test_newton_refinement.cpp LIBS wm_solvers wm_io LABELS unit)
wm_add_test(test_stationarity solvers/test_stationarity.cpp LIBS wm_solvers LABELS unit)
wm_add_test(test_serial_openmp_scope solvers/test_serial_openmp_scope.cpp LIBS wm_solvers LABELS unit)
wm_add_test(test_net_coarsening solvers/test_net_coarsening.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_coarse_to_fine solvers/test_coarse_to_fine.cpp LIBS wm_operations LABELS unit)
target_include_directories(test_coarse_to_fine PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # the standard problem
wm_add_test(test_optimize_net solvers/test_optimize_net.cpp LIBS wm_operations LABELS unit)
wm_add_test(test_box_pairs spatial/test_box_pairs.cpp LIBS wm_design LABELS unit)
wm_add_test(test_self_intersections spatial/test_self_intersections.cpp LIBS wm_design LABELS unit)
wm_add_test(test_curvature analysis/test_curvature.cpp LIBS wm_analysis LABELS unit)
wm_add_test(test_hazzidakis analysis/test_hazzidakis.cpp LIBS wm_analysis LABELS unit)
wm_add_test(test_curvature_budget analysis/test_curvature_budget.cpp LIBS wm_analysis LABELS unit)
wm_add_test(test_distributions analysis/test_distributions.cpp LIBS wm_analysis LABELS unit)
wm_add_test(test_design_analysis analysis/test_design_analysis.cpp LIBS wm_analysis LABELS unit)
wm_add_test(test_cli cli/test_cli.cpp LIBS wm_document LABELS cli)
add_dependencies(test_cli wiremesh-cli)
if(WM_BUILD_CERES_BACKEND AND WM_BUILD_GUI)
  add_dependencies(test_cli wm_ceres_backend)
  target_compile_definitions(test_cli PRIVATE WM_HAVE_CERES_PLUGIN)
  # The install tree finds its plugins as the build tree does.
  add_test(NAME test_install_tree COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
           -DPREFIX=${CMAKE_BINARY_DIR}/install-tree-test -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/install_tree.cmake)
  set_tests_properties(test_install_tree PROPERTIES LABELS cli TIMEOUT 300)
endif()

if(WM_BUILD_GUI)
  wm_add_test(test_layer_model ui/test_layer_model.cpp LIBS wm_ui LABELS unit ENV "QT_QPA_PLATFORM=offscreen")
  wm_add_test(test_background_job ui/test_background_job.cpp LIBS wm_ui LABELS unit ENV "QT_QPA_PLATFORM=offscreen")
  wm_add_test(test_autosave ui/test_autosave.cpp LIBS wm_ui LABELS unit ENV "QT_QPA_PLATFORM=offscreen")
  wm_add_test(test_form_grid ui/test_form_grid.cpp LIBS wm_ui LABELS unit ENV "QT_QPA_PLATFORM=offscreen")
  wm_add_test(test_analysis_report report/test_analysis_report.cpp LIBS wm_report LABELS unit ENV "QT_QPA_PLATFORM=offscreen")
  wm_add_test(test_main_window ui/test_main_window.cpp LIBS wm_ui LABELS gui)
  target_compile_definitions(test_main_window PRIVATE WM_GUI_PATH="$<TARGET_FILE:wiremesh>")
  target_link_libraries(test_main_window PRIVATE VTK::IOLegacy)
  # The FE hand-off read back with VTK's own XML readers.
  wm_add_test(test_fe_export fabrication/test_fe_export.cpp LIBS wm_fabrication VTK::IOXML LABELS unit)
  add_dependencies(test_main_window wiremesh wiremesh-cli)
endif()

wm_add_test(test_solver_backend solvers/test_solver_backend.cpp LIBS wm_solvers LABELS unit)
if(WM_BUILD_CERES_BACKEND)
  # A plugin for another interface version, for the loader's reports.
  add_library(wm_test_wrong_interface_plugin MODULE plugins/wrong_interface_plugin.cpp plugins/wrong_interface_plugin.json)
  target_link_libraries(wm_test_wrong_interface_plugin PRIVATE Qt6::Core)
  set_target_properties(wm_test_wrong_interface_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/test-plugins)
  wm_add_test(test_ceres_backend plugins/test_ceres_backend.cpp LIBS wm_solvers LABELS unit)
  add_dependencies(test_ceres_backend wm_ceres_backend wm_test_wrong_interface_plugin)
  target_compile_definitions(test_ceres_backend PRIVATE
    WM_PLUGIN_DIR="${WM_PLUGIN_OUTPUT_DIR}"
    WM_WRONG_INTERFACE_PLUGIN="$<TARGET_FILE:wm_test_wrong_interface_plugin>")
endif()

# The package order of docs/architecture.md, checked on every include.
add_test(NAME test_architecture COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layering.cmake)
set_tests_properties(test_architecture PROPERTIES LABELS unit TIMEOUT 60)
