<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wearsim cutting test" guid="{ae72a2eb-ea7b-7965-4b68-6456f30b2c02}" description="Report 3.4: a sheet sheared between a fixed die and a punch moving down, both rigid with sharp edges 0.05 mm apart, with mu(alpha) friction and Archard wear on both tools" generationTool="wearsim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Cutting" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/Pa">
      <BaseUnit kg="-1" m="1" s="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-06"/>
    </Unit>
    <Unit name="Pa/m">
      <BaseUnit kg="1" m="-2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="tool_displacement" valueReference="0" description="travel of the punch (the upper tool) downward into the sheet" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_force" valueReference="1" description="force of the hold-down pad under the sheet&apos;s left part, pressing it up against the punch (0: the report&apos;s free sheet)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulling_reaction" valueReference="2" description="punch force: the force of the sheet on the punch, upward positive (what the press pushes down with)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="punch_lateral_force" valueReference="3" description="force of the sheet on the punch along x (toward the die positive): what pushes the tools apart" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mu_avg" valueReference="4" description="sum |t_T| A / sum t_N A over the tool nodes in contact" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[1]" valueReference="5" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[2]" valueReference="6" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[3]" valueReference="7" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[4]" valueReference="8" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[5]" valueReference="9" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[6]" valueReference="10" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[7]" valueReference="11" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[8]" valueReference="12" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[9]" valueReference="13" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[10]" valueReference="14" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[11]" valueReference="15" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[12]" valueReference="16" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[13]" valueReference="17" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[14]" valueReference="18" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[15]" valueReference="19" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[16]" valueReference="20" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[17]" valueReference="21" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[18]" valueReference="22" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[19]" valueReference="23" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[20]" valueReference="24" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[21]" valueReference="25" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[22]" valueReference="26" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[23]" valueReference="27" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[24]" valueReference="28" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[25]" valueReference="29" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[26]" valueReference="30" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[27]" valueReference="31" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[28]" valueReference="32" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[29]" valueReference="33" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[30]" valueReference="34" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[31]" valueReference="35" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[32]" valueReference="36" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[33]" valueReference="37" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[34]" valueReference="38" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[35]" valueReference="39" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[36]" valueReference="40" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[37]" valueReference="41" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[38]" valueReference="42" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[39]" valueReference="43" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[40]" valueReference="44" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[41]" valueReference="45" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[42]" valueReference="46" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[43]" valueReference="47" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[44]" valueReference="48" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[45]" valueReference="49" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[46]" valueReference="50" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[47]" valueReference="51" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[48]" valueReference="52" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[49]" valueReference="53" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[50]" valueReference="54" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[51]" valueReference="55" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[52]" valueReference="56" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[53]" valueReference="57" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[54]" valueReference="58" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[55]" valueReference="59" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[56]" valueReference="60" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[57]" valueReference="61" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[58]" valueReference="62" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[59]" valueReference="63" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[60]" valueReference="64" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[61]" valueReference="65" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[62]" valueReference="66" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[63]" valueReference="67" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[64]" valueReference="68" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[65]" valueReference="69" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[66]" valueReference="70" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[67]" valueReference="71" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[68]" valueReference="72" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[69]" valueReference="73" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[70]" valueReference="74" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[71]" valueReference="75" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[72]" valueReference="76" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[73]" valueReference="77" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[74]" valueReference="78" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[75]" valueReference="79" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[76]" valueReference="80" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[77]" valueReference="81" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[78]" valueReference="82" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[79]" valueReference="83" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[80]" valueReference="84" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[81]" valueReference="85" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[82]" valueReference="86" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[83]" valueReference="87" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[84]" valueReference="88" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[85]" valueReference="89" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[86]" valueReference="90" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[87]" valueReference="91" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[88]" valueReference="92" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[89]" valueReference="93" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[90]" valueReference="94" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[91]" valueReference="95" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[92]" valueReference="96" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[93]" valueReference="97" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[94]" valueReference="98" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[95]" valueReference="99" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[96]" valueReference="100" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[97]" valueReference="101" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[98]" valueReference="102" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[99]" valueReference="103" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[100]" valueReference="104" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[101]" valueReference="105" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[102]" valueReference="106" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[103]" valueReference="107" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[104]" valueReference="108" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[105]" valueReference="109" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[106]" valueReference="110" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[107]" valueReference="111" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[108]" valueReference="112" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[109]" valueReference="113" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[110]" valueReference="114" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[111]" valueReference="115" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[112]" valueReference="116" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[113]" valueReference="117" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[114]" valueReference="118" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[115]" valueReference="119" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[116]" valueReference="120" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[117]" valueReference="121" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[118]" valueReference="122" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[119]" valueReference="123" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[120]" valueReference="124" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[121]" valueReference="125" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[122]" valueReference="126" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[123]" valueReference="127" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[124]" valueReference="128" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[125]" valueReference="129" description="Archard wear depth (K/H) sum t_N gamma of the punch at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[1]" valueReference="130" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[2]" valueReference="131" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[3]" valueReference="132" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[4]" valueReference="133" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[5]" valueReference="134" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[6]" valueReference="135" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[7]" valueReference="136" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[8]" valueReference="137" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[9]" valueReference="138" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[10]" valueReference="139" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[11]" valueReference="140" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[12]" valueReference="141" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[13]" valueReference="142" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[14]" valueReference="143" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[15]" valueReference="144" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[16]" valueReference="145" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[17]" valueReference="146" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[18]" valueReference="147" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[19]" valueReference="148" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[20]" valueReference="149" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[21]" valueReference="150" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[22]" valueReference="151" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[23]" valueReference="152" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[24]" valueReference="153" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[25]" valueReference="154" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[26]" valueReference="155" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[27]" valueReference="156" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[28]" valueReference="157" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[29]" valueReference="158" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[30]" valueReference="159" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[31]" valueReference="160" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[32]" valueReference="161" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[33]" valueReference="162" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[34]" valueReference="163" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[35]" valueReference="164" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[36]" valueReference="165" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[37]" valueReference="166" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[38]" valueReference="167" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[39]" valueReference="168" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[40]" valueReference="169" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[41]" valueReference="170" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[42]" valueReference="171" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[43]" valueReference="172" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[44]" valueReference="173" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[45]" valueReference="174" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[46]" valueReference="175" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[47]" valueReference="176" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[48]" valueReference="177" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[49]" valueReference="178" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[50]" valueReference="179" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[51]" valueReference="180" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[52]" valueReference="181" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[53]" valueReference="182" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[54]" valueReference="183" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[55]" valueReference="184" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[56]" valueReference="185" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[57]" valueReference="186" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[58]" valueReference="187" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[59]" valueReference="188" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[60]" valueReference="189" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[61]" valueReference="190" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[62]" valueReference="191" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[63]" valueReference="192" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[64]" valueReference="193" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[65]" valueReference="194" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[66]" valueReference="195" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[67]" valueReference="196" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[68]" valueReference="197" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[69]" valueReference="198" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[70]" valueReference="199" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[71]" valueReference="200" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[72]" valueReference="201" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[73]" valueReference="202" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[74]" valueReference="203" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[75]" valueReference="204" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[76]" valueReference="205" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[77]" valueReference="206" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[78]" valueReference="207" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[79]" valueReference="208" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[80]" valueReference="209" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[81]" valueReference="210" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[82]" valueReference="211" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[83]" valueReference="212" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[84]" valueReference="213" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[85]" valueReference="214" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[86]" valueReference="215" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[87]" valueReference="216" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[88]" valueReference="217" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[89]" valueReference="218" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[90]" valueReference="219" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[91]" valueReference="220" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[92]" valueReference="221" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[93]" valueReference="222" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[94]" valueReference="223" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[95]" valueReference="224" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[96]" valueReference="225" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[97]" valueReference="226" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[98]" valueReference="227" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[99]" valueReference="228" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[100]" valueReference="229" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[101]" valueReference="230" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[102]" valueReference="231" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[103]" valueReference="232" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[104]" valueReference="233" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[105]" valueReference="234" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[106]" valueReference="235" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[107]" valueReference="236" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[108]" valueReference="237" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[109]" valueReference="238" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[110]" valueReference="239" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[111]" valueReference="240" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[112]" valueReference="241" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[113]" valueReference="242" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[114]" valueReference="243" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[115]" valueReference="244" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[116]" valueReference="245" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[117]" valueReference="246" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[118]" valueReference="247" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[119]" valueReference="248" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[120]" valueReference="249" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[121]" valueReference="250" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[122]" valueReference="251" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[123]" valueReference="252" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[124]" valueReference="253" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[125]" valueReference="254" description="the report&apos;s unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[1]" valueReference="255" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0034739018064403227"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[2]" valueReference="256" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0033128536830955516"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[3]" valueReference="257" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0031591693312646987"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[4]" valueReference="258" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00301251204953341"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[5]" valueReference="259" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.002872560531837692"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[6]" valueReference="260" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0027390081635262306"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[7]" valueReference="261" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.002611562349609587"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[8]" valueReference="262" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00248994387372456"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[9]" valueReference="263" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0023738862864092873"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[10]" valueReference="264" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0022631353213488836"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[11]" valueReference="265" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00215744833831269"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[12]" valueReference="266" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.002056593791562685"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[13]" valueReference="267" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0019603507225684127"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[14]" valueReference="268" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.001868508275917033"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[15]" valueReference="269" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0017808652373579304"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[16]" valueReference="270" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0016972295929697802"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[17]" valueReference="271" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0016174181084842895"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[18]" valueReference="272" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0015412559278449518"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[19]" valueReference="273" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0014685761901213207"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[20]" valueReference="274" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0013992196639395127"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[21]" valueReference="275" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0013330343986280259"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[22]" valueReference="276" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0012698753913145812"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[23]" valueReference="277" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.001209604269244645"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[24]" valueReference="278" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0011520889866256305"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[25]" valueReference="279" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.001097203535332612"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[26]" valueReference="280" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0010448276688417382"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[27]" valueReference="281" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0009948466387865343"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[28]" valueReference="282" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0009471509435599077"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[29]" valueReference="283" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0009016360884110903"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[30]" valueReference="284" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0008582023565119217"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[31]" valueReference="285" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0008167545904908993"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[32]" valueReference="286" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0007772019839563846"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[33]" valueReference="287" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0007394578825522062"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[34]" valueReference="288" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0007034395941098066"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[35]" valueReference="289" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0006690682074810001"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[36]" valueReference="290" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0006362684196544293"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[37]" valueReference="291" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0006049683707769607"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[38]" valueReference="292" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0005750994867185608"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[39]" valueReference="293" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.000546596328835752"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[40]" valueReference="294" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0005193964506044848"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[41]" valueReference="295" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0004934402608083359"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[42]" valueReference="296" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00046867089298229783"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[43]" valueReference="297" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0004450340808261242"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[44]" valueReference="298" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0004224780393142806"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[45]" valueReference="299" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0004009533512420305"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[46]" valueReference="300" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00038041285895909163"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[47]" valueReference="301" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00036081156105366885"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[48]" valueReference="302" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0003421065137605104"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[49]" valueReference="303" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00032425673687698573"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[50]" valueReference="304" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0003072231239810623"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[51]" valueReference="305" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0002909683567544765"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[52]" valueReference="306" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00027545682322340116"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[53]" valueReference="307" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00026065453973747355"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[54]" valueReference="308" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0002465290765162647"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[55]" valueReference="309" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0002330494866000592"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[56]" valueReference="310" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00022018623804929583"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[57]" valueReference="311" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00020791114924412435"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[58]" valueReference="312" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00019619732714232764"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[59]" valueReference="313" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00018501910836033852"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[60]" valueReference="314" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00017435200294827657"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[61]" valueReference="315" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00016417264073581174"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[62]" valueReference="316" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00015445872013131634"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[63]" valueReference="317" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0001451889592621236"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[64]" valueReference="318" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00013634304934885444"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[65]" valueReference="319" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00012790161021165636"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[66]" valueReference="320" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00011984614781087677"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[67]" valueReference="321" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00011215901372915083"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[68]" valueReference="322" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00010482336650612911"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[69]" valueReference="323" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-9.782313474114046e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[70]" valueReference="324" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-9.114298188294834e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[71]" valueReference="325" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-8.476827262946384e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[72]" valueReference="326" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-7.868504086379691e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[73]" valueReference="327" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-7.287995905640488e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[74]" valueReference="328" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-6.734030906629452e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[75]" valueReference="329" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-6.205395427731464e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[76]" valueReference="330" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-5.700931300848655e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[77]" valueReference="331" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-5.219533314012592e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[78]" valueReference="332" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-4.760146790015707e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[79]" valueReference="333" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-4.321765275757716e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[80]" valueReference="334" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-3.903428337244375e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[81]" valueReference="335" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-3.504219455407886e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[82]" valueReference="336" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-3.123264018138894e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[83]" valueReference="337" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-2.7597274041307964e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[84]" valueReference="338" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-2.4128131543383892e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[85]" valueReference="339" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-2.0817612270452644e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[86]" valueReference="340" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-1.765846332715926e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[87]" valueReference="341" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-1.4643763449857517e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[88]" valueReference="342" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-1.1766907843065777e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[89]" valueReference="343" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-9.021593709263698e-6"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[90]" valueReference="344" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-6.401806440322399e-6"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[91]" valueReference="345" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-3.901806440322453e-6"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[92]" valueReference="346" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-1.9509032201612264e-6"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[93]" valueReference="347" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[94]" valueReference="348" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.9509032201612264e-6"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[95]" valueReference="349" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="3.901806440322453e-6"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[96]" valueReference="350" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="6.401806440322399e-6"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[97]" valueReference="351" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="9.107355286430697e-6"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[98]" valueReference="352" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.2035353109901337e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[99]" valueReference="353" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.5204089562980361e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[100]" valueReference="354" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.8633358064680027e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[101]" valueReference="355" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="2.2344579439787626e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[102]" valueReference="356" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="2.636093572341691e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[103]" valueReference="357" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="3.0707514966910046e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[104]" valueReference="358" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="3.5411467949610034e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[105]" valueReference="359" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="4.050217777540599e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[106]" valueReference="360" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="4.601144341342733e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[107]" valueReference="361" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="5.197367832936806e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[108]" valueReference="362" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="5.8426125448187265e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[109]" valueReference="363" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="6.540908979094562e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[110]" valueReference="364" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="7.296619023893092e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[111]" valueReference="365" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="8.11446319977187e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[112]" valueReference="366" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="8.99955014630991e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[113]" valueReference="367" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="9.957408533074431e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[114]" valueReference="368" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00010994021594292703"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[115]" valueReference="369" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00012115864502948526"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[116]" valueReference="370" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00013329944817759866"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[117]" valueReference="371" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0001464384625568802"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[118]" valueReference="372" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00016065776063402514"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[119]" valueReference="373" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00017604616283605967"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[120]" valueReference="374" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0001926997923645244"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[121]" valueReference="375" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00021072267562622393"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[122]" valueReference="376" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00023022739203111664"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[123]" valueReference="377" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0002513357772162856"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[124]" valueReference="378" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00027417968408866147"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[125]" valueReference="379" description="station along the punch&apos;s profile from its cutting edge: negative on its face, positive up its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0002989018064403237"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[1]" valueReference="380" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[2]" valueReference="381" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[3]" valueReference="382" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[4]" valueReference="383" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[5]" valueReference="384" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[6]" valueReference="385" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[7]" valueReference="386" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[8]" valueReference="387" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[9]" valueReference="388" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[10]" valueReference="389" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[11]" valueReference="390" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[12]" valueReference="391" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[13]" valueReference="392" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[14]" valueReference="393" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[15]" valueReference="394" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[16]" valueReference="395" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[17]" valueReference="396" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[18]" valueReference="397" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[19]" valueReference="398" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[20]" valueReference="399" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[21]" valueReference="400" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[22]" valueReference="401" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[23]" valueReference="402" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[24]" valueReference="403" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[25]" valueReference="404" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[26]" valueReference="405" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[27]" valueReference="406" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[28]" valueReference="407" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[29]" valueReference="408" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[30]" valueReference="409" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[31]" valueReference="410" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[32]" valueReference="411" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[33]" valueReference="412" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[34]" valueReference="413" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[35]" valueReference="414" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[36]" valueReference="415" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[37]" valueReference="416" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[38]" valueReference="417" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[39]" valueReference="418" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[40]" valueReference="419" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[41]" valueReference="420" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[42]" valueReference="421" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[43]" valueReference="422" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[44]" valueReference="423" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[45]" valueReference="424" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[46]" valueReference="425" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[47]" valueReference="426" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[48]" valueReference="427" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[49]" valueReference="428" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[50]" valueReference="429" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[51]" valueReference="430" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[52]" valueReference="431" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[53]" valueReference="432" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[54]" valueReference="433" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[55]" valueReference="434" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[56]" valueReference="435" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[57]" valueReference="436" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[58]" valueReference="437" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[59]" valueReference="438" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[60]" valueReference="439" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[61]" valueReference="440" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[62]" valueReference="441" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[63]" valueReference="442" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[64]" valueReference="443" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[65]" valueReference="444" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[66]" valueReference="445" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[67]" valueReference="446" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[68]" valueReference="447" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[69]" valueReference="448" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[70]" valueReference="449" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[71]" valueReference="450" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[72]" valueReference="451" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[73]" valueReference="452" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[74]" valueReference="453" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[75]" valueReference="454" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[76]" valueReference="455" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[77]" valueReference="456" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[78]" valueReference="457" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[79]" valueReference="458" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[80]" valueReference="459" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[81]" valueReference="460" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[82]" valueReference="461" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[83]" valueReference="462" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[84]" valueReference="463" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[85]" valueReference="464" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[86]" valueReference="465" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[87]" valueReference="466" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[88]" valueReference="467" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[89]" valueReference="468" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[90]" valueReference="469" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[91]" valueReference="470" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[92]" valueReference="471" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[93]" valueReference="472" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[94]" valueReference="473" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[95]" valueReference="474" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[96]" valueReference="475" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[97]" valueReference="476" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[98]" valueReference="477" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[99]" valueReference="478" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[100]" valueReference="479" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[101]" valueReference="480" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[102]" valueReference="481" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[103]" valueReference="482" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[104]" valueReference="483" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[105]" valueReference="484" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[106]" valueReference="485" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[107]" valueReference="486" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[108]" valueReference="487" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[109]" valueReference="488" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[110]" valueReference="489" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[111]" valueReference="490" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[112]" valueReference="491" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[113]" valueReference="492" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[114]" valueReference="493" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[115]" valueReference="494" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[116]" valueReference="495" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[117]" valueReference="496" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[118]" valueReference="497" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[119]" valueReference="498" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[120]" valueReference="499" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[121]" valueReference="500" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[122]" valueReference="501" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[123]" valueReference="502" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[124]" valueReference="503" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_wear_depth[125]" valueReference="504" description="Archard wear depth of the die (the lower tool) at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[1]" valueReference="505" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0034739018064403227"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[2]" valueReference="506" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0033128536830955516"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[3]" valueReference="507" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0031591693312646983"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[4]" valueReference="508" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00301251204953341"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[5]" valueReference="509" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0028725605318376925"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[6]" valueReference="510" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0027390081635262306"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[7]" valueReference="511" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0026115623496095874"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[8]" valueReference="512" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0024899438737245603"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[9]" valueReference="513" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.002373886286409287"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[10]" valueReference="514" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.002263135321348884"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[11]" valueReference="515" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00215744833831269"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[12]" valueReference="516" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0020565937915626854"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[13]" valueReference="517" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0019603507225684127"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[14]" valueReference="518" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.001868508275917033"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[15]" valueReference="519" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0017808652373579306"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[16]" valueReference="520" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0016972295929697805"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[17]" valueReference="521" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0016174181084842893"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[18]" valueReference="522" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.001541255927844952"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[19]" valueReference="523" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0014685761901213207"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[20]" valueReference="524" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0013992196639395122"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[21]" valueReference="525" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0013330343986280259"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[22]" valueReference="526" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0012698753913145812"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[23]" valueReference="527" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0012096042692446454"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[24]" valueReference="528" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0011520889866256305"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[25]" valueReference="529" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.001097203535332612"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[26]" valueReference="530" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0010448276688417378"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[27]" valueReference="531" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0009948466387865343"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[28]" valueReference="532" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0009471509435599077"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[29]" valueReference="533" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0009016360884110903"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[30]" valueReference="534" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0008582023565119213"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[31]" valueReference="535" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0008167545904908988"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[32]" valueReference="536" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0007772019839563842"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[33]" valueReference="537" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0007394578825522067"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[34]" valueReference="538" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0007034395941098066"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[35]" valueReference="539" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0006690682074810001"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[36]" valueReference="540" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0006362684196544293"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[37]" valueReference="541" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0006049683707769611"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[38]" valueReference="542" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0005750994867185608"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[39]" valueReference="543" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.000546596328835752"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[40]" valueReference="544" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0005193964506044844"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[41]" valueReference="545" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0004934402608083359"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[42]" valueReference="546" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00046867089298229783"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[43]" valueReference="547" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0004450340808261242"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[44]" valueReference="548" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0004224780393142806"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[45]" valueReference="549" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0004009533512420305"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[46]" valueReference="550" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00038041285895909163"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[47]" valueReference="551" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00036081156105366885"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[48]" valueReference="552" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0003421065137605104"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[49]" valueReference="553" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00032425673687698573"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[50]" valueReference="554" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0003072231239810623"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[51]" valueReference="555" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0002909683567544765"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[52]" valueReference="556" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00027545682322340116"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[53]" valueReference="557" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00026065453973747355"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[54]" valueReference="558" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0002465290765162647"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[55]" valueReference="559" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0002330494866000592"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[56]" valueReference="560" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00022018623804929583"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[57]" valueReference="561" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00020791114924412435"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[58]" valueReference="562" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00019619732714232764"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[59]" valueReference="563" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00018501910836033852"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[60]" valueReference="564" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00017435200294827657"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[61]" valueReference="565" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00016417264073581174"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[62]" valueReference="566" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00015445872013131634"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[63]" valueReference="567" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0001451889592621236"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[64]" valueReference="568" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00013634304934885444"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[65]" valueReference="569" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00012790161021165636"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[66]" valueReference="570" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00011984614781087677"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[67]" valueReference="571" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00011215901372915083"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[68]" valueReference="572" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00010482336650612911"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[69]" valueReference="573" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-9.782313474114046e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[70]" valueReference="574" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-9.114298188294834e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[71]" valueReference="575" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-8.476827262946384e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[72]" valueReference="576" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-7.868504086379691e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[73]" valueReference="577" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-7.287995905640488e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[74]" valueReference="578" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-6.734030906629452e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[75]" valueReference="579" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-6.205395427731464e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[76]" valueReference="580" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-5.700931300848655e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[77]" valueReference="581" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-5.219533314012592e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[78]" valueReference="582" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-4.760146790015707e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[79]" valueReference="583" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-4.321765275757716e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[80]" valueReference="584" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-3.903428337244375e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[81]" valueReference="585" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-3.504219455407886e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[82]" valueReference="586" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-3.123264018138894e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[83]" valueReference="587" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-2.7597274041307964e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[84]" valueReference="588" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-2.4128131543383892e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[85]" valueReference="589" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-2.0817612270452644e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[86]" valueReference="590" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-1.765846332715926e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[87]" valueReference="591" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-1.4643763449857517e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[88]" valueReference="592" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-1.1766907843065777e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[89]" valueReference="593" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-9.021593709263698e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[90]" valueReference="594" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-6.401806440322399e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[91]" valueReference="595" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-3.901806440322453e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[92]" valueReference="596" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-1.9509032201612264e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[93]" valueReference="597" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[94]" valueReference="598" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.9509032201612264e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[95]" valueReference="599" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="3.901806440322453e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[96]" valueReference="600" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="6.401806440322399e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[97]" valueReference="601" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="9.107355286430697e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[98]" valueReference="602" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.2035353109901337e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[99]" valueReference="603" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.5204089562980805e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[100]" valueReference="604" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.863335806468047e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[101]" valueReference="605" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="2.2344579439787626e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[102]" valueReference="606" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="2.636093572341691e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[103]" valueReference="607" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="3.07075149669096e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[104]" valueReference="608" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="3.541146794960959e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[105]" valueReference="609" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="4.050217777540555e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[106]" valueReference="610" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="4.601144341342689e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[107]" valueReference="611" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="5.1973678329367616e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[108]" valueReference="612" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="5.8426125448187265e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[109]" valueReference="613" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="6.540908979094562e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[110]" valueReference="614" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="7.296619023893092e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[111]" valueReference="615" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="8.11446319977187e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[112]" valueReference="616" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="8.999550146309865e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[113]" valueReference="617" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="9.957408533074341e-5"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[114]" valueReference="618" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00010994021594292613"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[115]" valueReference="619" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00012115864502948437"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[116]" valueReference="620" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00013329944817759776"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[117]" valueReference="621" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0001464384625568793"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[118]" valueReference="622" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00016065776063402428"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[119]" valueReference="623" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00017604616283605878"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[120]" valueReference="624" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0001926997923645235"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[121]" valueReference="625" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00021072267562622304"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[122]" valueReference="626" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00023022739203111574"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[123]" valueReference="627" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00025133577721628476"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[124]" valueReference="628" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00027417968408866055"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_station_s[125]" valueReference="629" description="station along the die&apos;s profile from its cutting edge: negative on its face, positive down its flank" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00029890180644032285"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_force_x" valueReference="630" description="force of the sheet on the die, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lower_tool_force_y" valueReference="631" description="force of the sheet on the die, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="punch_travel" valueReference="632" description="travel of the punch downward (tool_displacement, as reached)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="hold_down_force" valueReference="633" description="force of the hold-down pad on the sheet, upward positive (blank_holder_force, as reached)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hold_down_travel" valueReference="634" description="travel of the hold-down pad downward, as the sheet pushes it" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="min_jacobian_ratio" valueReference="635" description="smallest det F over the sheet&apos;s Gauss points (det J / det J0 of the bilinear elements): an element inverts at 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="shear_zone_plastic_strain" valueReference="636" description="mean equivalent plastic strain of the Gauss points between the two cutting edges" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="max_wear_depth" valueReference="637" description="largest wear depth over all tool nodes (punch and die), whatever the stations" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="max_penetration" valueReference="638" description="largest penetration of a tool node" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="newton_iterations" valueReference="639" description="Newton iterations of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="increments" valueReference="640" description="internal increments of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="converged" valueReference="641" description="the last step converged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="mu0" valueReference="642" description="friction coefficient of the virgin surface" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.144"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a1" valueReference="643" description="mu(alpha) coefficient of alpha^1: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="-6.66e-10"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a2" valueReference="644" description="mu(alpha) coefficient of alpha^2: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a3" valueReference="645" description="mu(alpha) coefficient of alpha^3: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a4" valueReference="646" description="mu(alpha) coefficient of alpha^4: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a5" valueReference="647" description="mu(alpha) coefficient of alpha^5: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="648" description="0: alpha = accumulated slip, 1: alpha = frictional work density" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="K_over_H" valueReference="649" description="Archard wear coefficient over hardness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" start="1.56e-14"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_normal" valueReference="650" description="normal penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="3e17"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_tangential" valueReference="651" description="tangential penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="3000000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="652" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="210000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="653" description="Poisson&apos;s ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_k" valueReference="654" description="sigma_y = k (eps0 + eps_p)^n: k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="536000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_eps0" valueReference="655" description="sigma_y = k (eps0 + eps_p)^n: eps0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0033"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_n" valueReference="656" description="sigma_y = k (eps0 + eps_p)^n: n" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.21"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="657" description="out-of-plane width that turns forces per unit thickness into newtons" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_refinement" valueReference="658" description="element subdivision factor of the meshes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_increment" valueReference="659" description="largest internal increment of the load parameter (time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_travel_increment" valueReference="660" description="largest change of a displacement input per internal increment, 0 for none: a step that drives further is cut into equal increments within it, so coarser communication steps give the answers of steps of this size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="max_increments_per_step" valueReference="661" description="a step needing more internal increments returns fmi2Discard (bounded work per doStep)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="newton_tolerance" valueReference="662" description="relative residual tolerance of Newton&apos;s method" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_discretization" valueReference="663" description="0: node-to-segment (the report&apos;s method), 1: segment-to-segment mortar" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hold_down_pad" valueReference="664" description="no hold-down pad (the report), or the pad under the sheet&apos;s left part that blank_holder_force presses up: 0 (none), 1 (pad)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="665" description="stroke number: raising it starts a new workpiece in its initial state on the worn tools (their wear and alpha carried over); the other inputs then start again from zero" causality="input" variability="discrete">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_per_simulated_stroke" valueReference="666" description="strokes each simulated stroke stands for: its wear is multiplied by this (alpha, and so mu, is not)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="update_tool_geometry" valueReference="667" description="between strokes the rigid tools&apos; surfaces move inward by their wear depth along their normals, so that the pressure and the wear redistribute" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_done" valueReference="668" description="strokes finished on the tools: simulated strokes finished (by raising stroke) times strokes_per_simulated_stroke" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[1]" valueReference="669" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[2]" valueReference="670" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[3]" valueReference="671" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[4]" valueReference="672" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[5]" valueReference="673" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[6]" valueReference="674" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[7]" valueReference="675" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[8]" valueReference="676" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[9]" valueReference="677" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[10]" valueReference="678" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[11]" valueReference="679" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[12]" valueReference="680" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[13]" valueReference="681" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[14]" valueReference="682" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[15]" valueReference="683" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[16]" valueReference="684" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[17]" valueReference="685" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[18]" valueReference="686" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[19]" valueReference="687" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[20]" valueReference="688" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[21]" valueReference="689" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[22]" valueReference="690" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[23]" valueReference="691" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[24]" valueReference="692" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[25]" valueReference="693" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[26]" valueReference="694" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[27]" valueReference="695" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[28]" valueReference="696" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[29]" valueReference="697" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[30]" valueReference="698" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[31]" valueReference="699" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[32]" valueReference="700" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[33]" valueReference="701" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[34]" valueReference="702" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[35]" valueReference="703" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[36]" valueReference="704" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[37]" valueReference="705" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[38]" valueReference="706" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[39]" valueReference="707" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[40]" valueReference="708" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[41]" valueReference="709" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[42]" valueReference="710" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[43]" valueReference="711" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[44]" valueReference="712" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[45]" valueReference="713" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[46]" valueReference="714" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[47]" valueReference="715" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[48]" valueReference="716" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[49]" valueReference="717" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[50]" valueReference="718" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[51]" valueReference="719" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[52]" valueReference="720" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[53]" valueReference="721" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[54]" valueReference="722" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[55]" valueReference="723" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[56]" valueReference="724" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[57]" valueReference="725" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[58]" valueReference="726" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[59]" valueReference="727" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[60]" valueReference="728" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[61]" valueReference="729" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[62]" valueReference="730" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[63]" valueReference="731" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[64]" valueReference="732" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[65]" valueReference="733" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[66]" valueReference="734" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[67]" valueReference="735" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[68]" valueReference="736" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[69]" valueReference="737" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[70]" valueReference="738" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[71]" valueReference="739" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[72]" valueReference="740" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[73]" valueReference="741" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[74]" valueReference="742" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[75]" valueReference="743" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[76]" valueReference="744" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[77]" valueReference="745" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[78]" valueReference="746" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[79]" valueReference="747" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[80]" valueReference="748" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[81]" valueReference="749" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[82]" valueReference="750" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[83]" valueReference="751" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[84]" valueReference="752" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[85]" valueReference="753" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[86]" valueReference="754" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[87]" valueReference="755" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[88]" valueReference="756" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[89]" valueReference="757" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[90]" valueReference="758" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[91]" valueReference="759" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[92]" valueReference="760" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[93]" valueReference="761" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[94]" valueReference="762" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[95]" valueReference="763" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[96]" valueReference="764" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[97]" valueReference="765" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[98]" valueReference="766" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[99]" valueReference="767" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[100]" valueReference="768" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[101]" valueReference="769" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[102]" valueReference="770" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[103]" valueReference="771" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[104]" valueReference="772" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[105]" valueReference="773" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[106]" valueReference="774" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[107]" valueReference="775" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[108]" valueReference="776" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[109]" valueReference="777" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[110]" valueReference="778" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[111]" valueReference="779" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[112]" valueReference="780" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[113]" valueReference="781" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[114]" valueReference="782" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[115]" valueReference="783" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[116]" valueReference="784" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[117]" valueReference="785" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[118]" valueReference="786" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[119]" valueReference="787" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[120]" valueReference="788" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[121]" valueReference="789" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[122]" valueReference="790" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[123]" valueReference="791" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[124]" valueReference="792" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[125]" valueReference="793" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="threads" valueReference="794" description="threads of each step&apos;s element and contact kernels, 0 for all the cores the process may use; the answers are the same bit for bit for any number: set 1 where a study runs one FMU per core" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="256" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
