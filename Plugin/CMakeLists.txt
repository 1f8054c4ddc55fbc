# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin: server-manager XML over the RidgeValley::Filters classes, nothing else.
paraview_add_plugin(RidgeValley
  VERSION "${PROJECT_VERSION}"
  MODULES RidgeValley::Filters
  SERVER_MANAGER_XML RidgeValley.xml)
