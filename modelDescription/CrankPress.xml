<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wearsim crank press" guid="{680d7fa9-043b-1c73-4d47-e796d8df9564}" description="A crank press for the press line: the ram follows the slider-crank motion, the frame springs under the process force, and each revolution is one stroke of the forming tool" generationTool="wearsim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CrankPress" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="6.0" stepSize="0.0078125"/>
  <ModelVariables>
    <ScalarVariable name="process_force" valueReference="0" description="process force on the tool (the wear FMU&apos;s pulling reaction): the frame springs under it" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tool_displacement" valueReference="1" description="displacement that reaches the tool: ram travel past contact less the frame deflection; held at its bottom value on the return stroke" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_force" valueReference="2" description="die-cushion force: builds up while the ram closes, full from contact on" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="3" description="revolutions completed: the number of the running stroke, from 0" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="ram_position" valueReference="4" description="ram position below top dead centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="crank_angle" valueReference="5" description="crank angle in the running revolution, 0 at top dead centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame_deflection" valueReference="6" description="frame deflection process_force / frame_stiffness while the tool is on the part" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_per_minute" valueReference="7" description="crank speed [1/min]: one stroke per revolution" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="crank_radius" valueReference="8" description="crank radius: the ram&apos;s stroke is twice it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="rod_length" valueReference="9" description="connecting rod length, longer than the crank radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="draw_depth" valueReference="10" description="ram travel from where the tool meets the part to bottom dead centre: the tool displacement of a stroke with a rigid frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="frame_stiffness" valueReference="11" description="stiffness of the frame between drive and tool" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" start="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cushion_force" valueReference="12" description="die-cushion (blank holder) force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="1507.7"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
