<?xml version="1.0" ?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- ParaView's Qt test playback: Filters > Submap Mesh (the plugin's menu action) on the
     face gui_menu_path_open.py selected, then Apply in the Properties panel, with the
     filter's defaults (ElementSize 1). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/pqProxyGroupMenuManager0/SubmapMesh" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
</pqevents>
