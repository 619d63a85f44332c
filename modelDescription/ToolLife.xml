<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wearsim tool life" guid="{a5a2f501-a8eb-9cb8-b2d5-1e6d74add2c1}" description="A tool-life model for the press line: the wear of each finished stroke, the strokes left to a wear limit and when to regrind" generationTool="wearsim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ToolLife" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="6.0" stepSize="0.0078125"/>
  <ModelVariables>
    <ScalarVariable name="wear_depth" valueReference="0" description="the tool&apos;s largest wear depth (a wear FMU&apos;s max_wear_depth)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_done" valueReference="1" description="strokes finished on the tool (a wear FMU&apos;s strokes_done)" causality="input" variability="discrete">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_per_stroke" valueReference="2" description="wear per stroke of the strokes finished last; 0 until a stroke has finished" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="remaining_strokes" valueReference="3" description="strokes left until the wear reaches wear_limit at that rate; 0 until a stroke has finished" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="predicted_tool_life" valueReference="4" description="the stroke at which the wear reaches wear_limit (when to regrind); 0 until a stroke has finished" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="regrind_due" valueReference="5" description="the wear has reached wear_limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wear_limit" valueReference="6" description="wear depth at which the tool is reground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="1e-5"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
