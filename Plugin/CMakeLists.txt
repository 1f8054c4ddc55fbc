# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin: server-manager XML over the RidgeValley::Filters classes, and the display
# defaults of the lines (vtkRidgeValleyPluginSettings.cxx).
paraview_add_plugin(RidgeValley
  VERSION "${PROJECT_VERSION}"
  MODULES RidgeValley::Filters
  SOURCES vtkRidgeValleyPluginSettings.cxx
  SERVER_MANAGER_XML RidgeValley.xml)
target_link_libraries(RidgeValley PRIVATE ParaView::RemotingServerManager)
