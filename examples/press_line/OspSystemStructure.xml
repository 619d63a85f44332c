<?xml version="1.0" encoding="UTF-8"?>
<!-- The press line for libcosim: the system of SystemStructure.ssd (same FMUs, same
     connections, every parameter at its default), run with the fixed-step master at the step
     press_line.py uses. The FMUs are the ones ./build_fmu.sh writes to dist/. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.0078125</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="press" source="../../dist/CrankPress.fmu"/>
    <Simulator name="forming" source="../../dist/BendingUnderTension.fmu"/>
    <Simulator name="tool_life" source="../../dist/ToolLife.fmu"/>
  </Simulators>
  <Connections>
    <VariableConnection>
      <Variable simulator="press" name="tool_displacement"/>
      <Variable simulator="forming" name="tool_displacement"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="press" name="blank_holder_force"/>
      <Variable simulator="forming" name="blank_holder_force"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="press" name="stroke"/>
      <Variable simulator="forming" name="stroke"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="forming" name="pulling_reaction"/>
      <Variable simulator="press" name="process_force"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="forming" name="max_wear_depth"/>
      <Variable simulator="tool_life" name="wear_depth"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="forming" name="strokes_done"/>
      <Variable simulator="tool_life" name="strokes_done"/>
    </VariableConnection>
  </Connections>
</OspSystemStructure>
