# wm_report: report plots with Qt Charts (widgets, no VTK, no display needed
# under the offscreen platform), shared by the workbench and wiremesh-cli.
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts Svg)
wm_add_library(wm_report
  SOURCES analysis_report.cpp comparison_plots.cpp flattened_net.cpp net_picture.cpp
  PUBLIC_DEPS wm_operations Qt6::Widgets Qt6::Charts Qt6::Svg)
