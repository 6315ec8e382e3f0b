<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.exosuit_workbench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Exosuit Workbench</name>
  <summary>Design cable-driven walking-assistance exosuits from gait data</summary>
  <description>
    <p>
      Exosuit Workbench loads real gait data (WBDS text files, C3D, OpenSim TRC/MOT), computes the
      3D inverse dynamics of both legs, routes assistance cables on a 3D body model, and computes
      cable tension, motor torque and power. A principal component analysis of the population's
      cable extensions sizes a pulley train in which one motor drives all six joints.
    </p>
    <p>Design engineers, researchers and teachers use it interactively and export pulley, gear and
      motor specifications with CAD-ready pulley meshes.</p>
  </description>
  <launchable type="desktop-id">exosuit-workbench.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <provides>
    <binary>exosuit-workbench</binary>
    <binary>exosuit</binary>
  </provides>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
