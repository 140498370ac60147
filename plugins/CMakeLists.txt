# Loadable backends and exporters (Qt plugins). The solver-backend interface and
# the Ceres reference backend arrive with the backends issue; see plugins/README.md.
