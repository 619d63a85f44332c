<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wearsim draw bead simulator" guid="{fa85081d-415f-6bfd-e3f4-bf8734b0df28}" description="Report 3.3: a strip bent by three fixed rigid rollers and drawn through them, with mu(alpha) friction and Archard wear on the rollers" generationTool="wearsim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DrawBead" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="deg">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="1.1" stepSize="0.005"/>
  <ModelVariables>
    <ScalarVariable name="tool_displacement" valueReference="0" description="draw of the strip&apos;s right end (+x), the stroke" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bead_displacement" valueReference="1" description="travel of the upper roller downward, the bead depth (bead_control = 0)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_force" valueReference="2" description="force pressing the upper roller down (bead_control = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulling_reaction" valueReference="3" description="drawing force F_D: the pull on the strip&apos;s right end" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="clamping_force" valueReference="4" description="clamping force F_C: the force of the strip on the upper roller, upward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mu_avg" valueReference="5" description="sum |t_T| A / sum t_N A over the roller nodes in contact" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[1]" valueReference="6" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[2]" valueReference="7" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[3]" valueReference="8" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[4]" valueReference="9" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[5]" valueReference="10" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[6]" valueReference="11" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[7]" valueReference="12" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[8]" valueReference="13" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[9]" valueReference="14" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[10]" valueReference="15" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[11]" valueReference="16" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[12]" valueReference="17" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[13]" valueReference="18" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[14]" valueReference="19" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[15]" valueReference="20" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[16]" valueReference="21" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[17]" valueReference="22" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[18]" valueReference="23" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[19]" valueReference="24" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[20]" valueReference="25" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[21]" valueReference="26" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[22]" valueReference="27" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[23]" valueReference="28" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[24]" valueReference="29" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[25]" valueReference="30" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[26]" valueReference="31" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[27]" valueReference="32" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[28]" valueReference="33" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[29]" valueReference="34" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[30]" valueReference="35" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[31]" valueReference="36" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[32]" valueReference="37" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[33]" valueReference="38" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[34]" valueReference="39" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[35]" valueReference="40" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[36]" valueReference="41" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[37]" valueReference="42" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[38]" valueReference="43" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[39]" valueReference="44" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[40]" valueReference="45" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[41]" valueReference="46" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[42]" valueReference="47" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[43]" valueReference="48" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[44]" valueReference="49" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[45]" valueReference="50" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[46]" valueReference="51" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[47]" valueReference="52" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[48]" valueReference="53" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[49]" valueReference="54" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[50]" valueReference="55" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[51]" valueReference="56" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[52]" valueReference="57" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[53]" valueReference="58" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[54]" valueReference="59" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[55]" valueReference="60" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[56]" valueReference="61" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[57]" valueReference="62" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[58]" valueReference="63" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[59]" valueReference="64" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[60]" valueReference="65" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[61]" valueReference="66" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[62]" valueReference="67" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[63]" valueReference="68" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[64]" valueReference="69" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[65]" valueReference="70" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[66]" valueReference="71" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[67]" valueReference="72" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[68]" valueReference="73" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[69]" valueReference="74" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[70]" valueReference="75" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[71]" valueReference="76" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[72]" valueReference="77" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[73]" valueReference="78" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[74]" valueReference="79" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[75]" valueReference="80" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[76]" valueReference="81" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[77]" valueReference="82" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[78]" valueReference="83" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[79]" valueReference="84" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[80]" valueReference="85" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[81]" valueReference="86" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[82]" valueReference="87" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[83]" valueReference="88" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[84]" valueReference="89" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[85]" valueReference="90" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[86]" valueReference="91" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[87]" valueReference="92" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[88]" valueReference="93" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[89]" valueReference="94" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[90]" valueReference="95" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[91]" valueReference="96" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[92]" valueReference="97" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[93]" valueReference="98" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[94]" valueReference="99" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[95]" valueReference="100" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[96]" valueReference="101" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[97]" valueReference="102" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[98]" valueReference="103" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[99]" valueReference="104" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[100]" valueReference="105" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[101]" valueReference="106" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[102]" valueReference="107" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[103]" valueReference="108" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[104]" valueReference="109" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[105]" valueReference="110" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[106]" valueReference="111" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[107]" valueReference="112" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[108]" valueReference="113" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[109]" valueReference="114" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[110]" valueReference="115" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[111]" valueReference="116" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[112]" valueReference="117" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[113]" valueReference="118" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[114]" valueReference="119" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[115]" valueReference="120" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[116]" valueReference="121" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[117]" valueReference="122" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[118]" valueReference="123" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[119]" valueReference="124" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[120]" valueReference="125" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[121]" valueReference="126" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[122]" valueReference="127" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[123]" valueReference="128" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[124]" valueReference="129" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[125]" valueReference="130" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[126]" valueReference="131" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[127]" valueReference="132" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[128]" valueReference="133" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[129]" valueReference="134" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[130]" valueReference="135" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[131]" valueReference="136" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[132]" valueReference="137" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[133]" valueReference="138" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[134]" valueReference="139" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[135]" valueReference="140" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[136]" valueReference="141" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[137]" valueReference="142" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[138]" valueReference="143" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[139]" valueReference="144" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[140]" valueReference="145" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[141]" valueReference="146" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[142]" valueReference="147" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[143]" valueReference="148" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[144]" valueReference="149" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[145]" valueReference="150" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[146]" valueReference="151" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[147]" valueReference="152" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[148]" valueReference="153" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[149]" valueReference="154" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[150]" valueReference="155" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[151]" valueReference="156" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[152]" valueReference="157" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[153]" valueReference="158" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[154]" valueReference="159" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[155]" valueReference="160" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[156]" valueReference="161" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[157]" valueReference="162" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[158]" valueReference="163" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[159]" valueReference="164" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[160]" valueReference="165" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[161]" valueReference="166" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[162]" valueReference="167" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[163]" valueReference="168" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[164]" valueReference="169" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[165]" valueReference="170" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[166]" valueReference="171" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[167]" valueReference="172" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[168]" valueReference="173" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[169]" valueReference="174" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[170]" valueReference="175" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[171]" valueReference="176" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[172]" valueReference="177" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[173]" valueReference="178" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[174]" valueReference="179" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[175]" valueReference="180" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[176]" valueReference="181" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[177]" valueReference="182" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[178]" valueReference="183" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[179]" valueReference="184" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[180]" valueReference="185" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[181]" valueReference="186" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[182]" valueReference="187" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[183]" valueReference="188" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[184]" valueReference="189" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[185]" valueReference="190" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[186]" valueReference="191" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[187]" valueReference="192" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[188]" valueReference="193" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[189]" valueReference="194" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[190]" valueReference="195" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[191]" valueReference="196" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[192]" valueReference="197" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[1]" valueReference="198" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[2]" valueReference="199" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[3]" valueReference="200" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[4]" valueReference="201" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[5]" valueReference="202" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[6]" valueReference="203" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[7]" valueReference="204" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[8]" valueReference="205" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[9]" valueReference="206" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[10]" valueReference="207" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[11]" valueReference="208" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[12]" valueReference="209" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[13]" valueReference="210" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[14]" valueReference="211" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[15]" valueReference="212" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[16]" valueReference="213" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[17]" valueReference="214" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[18]" valueReference="215" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[19]" valueReference="216" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[20]" valueReference="217" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[21]" valueReference="218" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[22]" valueReference="219" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[23]" valueReference="220" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[24]" valueReference="221" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[25]" valueReference="222" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[26]" valueReference="223" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[27]" valueReference="224" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[28]" valueReference="225" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[29]" valueReference="226" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[30]" valueReference="227" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[31]" valueReference="228" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[32]" valueReference="229" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[33]" valueReference="230" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[34]" valueReference="231" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[35]" valueReference="232" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[36]" valueReference="233" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[37]" valueReference="234" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[38]" valueReference="235" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[39]" valueReference="236" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[40]" valueReference="237" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[41]" valueReference="238" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[42]" valueReference="239" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[43]" valueReference="240" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[44]" valueReference="241" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[45]" valueReference="242" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[46]" valueReference="243" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[47]" valueReference="244" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[48]" valueReference="245" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[49]" valueReference="246" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[50]" valueReference="247" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[51]" valueReference="248" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[52]" valueReference="249" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[53]" valueReference="250" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[54]" valueReference="251" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[55]" valueReference="252" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[56]" valueReference="253" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[57]" valueReference="254" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[58]" valueReference="255" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[59]" valueReference="256" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[60]" valueReference="257" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[61]" valueReference="258" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[62]" valueReference="259" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[63]" valueReference="260" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[64]" valueReference="261" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[65]" valueReference="262" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[66]" valueReference="263" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[67]" valueReference="264" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[68]" valueReference="265" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[69]" valueReference="266" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[70]" valueReference="267" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[71]" valueReference="268" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[72]" valueReference="269" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[73]" valueReference="270" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[74]" valueReference="271" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[75]" valueReference="272" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[76]" valueReference="273" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[77]" valueReference="274" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[78]" valueReference="275" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[79]" valueReference="276" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[80]" valueReference="277" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[81]" valueReference="278" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[82]" valueReference="279" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[83]" valueReference="280" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[84]" valueReference="281" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[85]" valueReference="282" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[86]" valueReference="283" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[87]" valueReference="284" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[88]" valueReference="285" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[89]" valueReference="286" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[90]" valueReference="287" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[91]" valueReference="288" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[92]" valueReference="289" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[93]" valueReference="290" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[94]" valueReference="291" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[95]" valueReference="292" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[96]" valueReference="293" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[97]" valueReference="294" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[98]" valueReference="295" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[99]" valueReference="296" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[100]" valueReference="297" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[101]" valueReference="298" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[102]" valueReference="299" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[103]" valueReference="300" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[104]" valueReference="301" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[105]" valueReference="302" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[106]" valueReference="303" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[107]" valueReference="304" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[108]" valueReference="305" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[109]" valueReference="306" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[110]" valueReference="307" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[111]" valueReference="308" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[112]" valueReference="309" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[113]" valueReference="310" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[114]" valueReference="311" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[115]" valueReference="312" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[116]" valueReference="313" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[117]" valueReference="314" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[118]" valueReference="315" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[119]" valueReference="316" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[120]" valueReference="317" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[121]" valueReference="318" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[122]" valueReference="319" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[123]" valueReference="320" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[124]" valueReference="321" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[125]" valueReference="322" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[126]" valueReference="323" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[127]" valueReference="324" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[128]" valueReference="325" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[129]" valueReference="326" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[130]" valueReference="327" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[131]" valueReference="328" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[132]" valueReference="329" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[133]" valueReference="330" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[134]" valueReference="331" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[135]" valueReference="332" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[136]" valueReference="333" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[137]" valueReference="334" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[138]" valueReference="335" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[139]" valueReference="336" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[140]" valueReference="337" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[141]" valueReference="338" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[142]" valueReference="339" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[143]" valueReference="340" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[144]" valueReference="341" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[145]" valueReference="342" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[146]" valueReference="343" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[147]" valueReference="344" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[148]" valueReference="345" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[149]" valueReference="346" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[150]" valueReference="347" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[151]" valueReference="348" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[152]" valueReference="349" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[153]" valueReference="350" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[154]" valueReference="351" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[155]" valueReference="352" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[156]" valueReference="353" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[157]" valueReference="354" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[158]" valueReference="355" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[159]" valueReference="356" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[160]" valueReference="357" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[161]" valueReference="358" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[162]" valueReference="359" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[163]" valueReference="360" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[164]" valueReference="361" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[165]" valueReference="362" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[166]" valueReference="363" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[167]" valueReference="364" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[168]" valueReference="365" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[169]" valueReference="366" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[170]" valueReference="367" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[171]" valueReference="368" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[172]" valueReference="369" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[173]" valueReference="370" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[174]" valueReference="371" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[175]" valueReference="372" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[176]" valueReference="373" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[177]" valueReference="374" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[178]" valueReference="375" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[179]" valueReference="376" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[180]" valueReference="377" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[181]" valueReference="378" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[182]" valueReference="379" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[183]" valueReference="380" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[184]" valueReference="381" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[185]" valueReference="382" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[186]" valueReference="383" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[187]" valueReference="384" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[188]" valueReference="385" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[189]" valueReference="386" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[190]" valueReference="387" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[191]" valueReference="388" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[192]" valueReference="389" description="the report&apos;s unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[1]" valueReference="390" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[2]" valueReference="391" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[3]" valueReference="392" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[4]" valueReference="393" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[5]" valueReference="394" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[6]" valueReference="395" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[7]" valueReference="396" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[8]" valueReference="397" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[9]" valueReference="398" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[10]" valueReference="399" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[11]" valueReference="400" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[12]" valueReference="401" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[13]" valueReference="402" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[14]" valueReference="403" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[15]" valueReference="404" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[16]" valueReference="405" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[17]" valueReference="406" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[18]" valueReference="407" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[19]" valueReference="408" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[20]" valueReference="409" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[21]" valueReference="410" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[22]" valueReference="411" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[23]" valueReference="412" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[24]" valueReference="413" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[25]" valueReference="414" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[26]" valueReference="415" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[27]" valueReference="416" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[28]" valueReference="417" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[29]" valueReference="418" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[30]" valueReference="419" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[31]" valueReference="420" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[32]" valueReference="421" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[33]" valueReference="422" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[34]" valueReference="423" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[35]" valueReference="424" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[36]" valueReference="425" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[37]" valueReference="426" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[38]" valueReference="427" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[39]" valueReference="428" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[40]" valueReference="429" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[41]" valueReference="430" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[42]" valueReference="431" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[43]" valueReference="432" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[44]" valueReference="433" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[45]" valueReference="434" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[46]" valueReference="435" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[47]" valueReference="436" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[48]" valueReference="437" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[49]" valueReference="438" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[50]" valueReference="439" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[51]" valueReference="440" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[52]" valueReference="441" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[53]" valueReference="442" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[54]" valueReference="443" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[55]" valueReference="444" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[56]" valueReference="445" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[57]" valueReference="446" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[58]" valueReference="447" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[59]" valueReference="448" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[60]" valueReference="449" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[61]" valueReference="450" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[62]" valueReference="451" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[63]" valueReference="452" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[64]" valueReference="453" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[65]" valueReference="454" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[66]" valueReference="455" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[67]" valueReference="456" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[68]" valueReference="457" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[69]" valueReference="458" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[70]" valueReference="459" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[71]" valueReference="460" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[72]" valueReference="461" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[73]" valueReference="462" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[74]" valueReference="463" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[75]" valueReference="464" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[76]" valueReference="465" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[77]" valueReference="466" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[78]" valueReference="467" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[79]" valueReference="468" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[80]" valueReference="469" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[81]" valueReference="470" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[82]" valueReference="471" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[83]" valueReference="472" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[84]" valueReference="473" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[85]" valueReference="474" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[86]" valueReference="475" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[87]" valueReference="476" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[88]" valueReference="477" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[89]" valueReference="478" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[90]" valueReference="479" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[91]" valueReference="480" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[92]" valueReference="481" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[93]" valueReference="482" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[94]" valueReference="483" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[95]" valueReference="484" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[96]" valueReference="485" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[97]" valueReference="486" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[98]" valueReference="487" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[99]" valueReference="488" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[100]" valueReference="489" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[101]" valueReference="490" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[102]" valueReference="491" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[103]" valueReference="492" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[104]" valueReference="493" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[105]" valueReference="494" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[106]" valueReference="495" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[107]" valueReference="496" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[108]" valueReference="497" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[109]" valueReference="498" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[110]" valueReference="499" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[111]" valueReference="500" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[112]" valueReference="501" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[113]" valueReference="502" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[114]" valueReference="503" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[115]" valueReference="504" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[116]" valueReference="505" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[117]" valueReference="506" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[118]" valueReference="507" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[119]" valueReference="508" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[120]" valueReference="509" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[121]" valueReference="510" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[122]" valueReference="511" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[123]" valueReference="512" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[124]" valueReference="513" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[125]" valueReference="514" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[126]" valueReference="515" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[127]" valueReference="516" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[128]" valueReference="517" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[129]" valueReference="518" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[130]" valueReference="519" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[131]" valueReference="520" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[132]" valueReference="521" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[133]" valueReference="522" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[134]" valueReference="523" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[135]" valueReference="524" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[136]" valueReference="525" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[137]" valueReference="526" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[138]" valueReference="527" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[139]" valueReference="528" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[140]" valueReference="529" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[141]" valueReference="530" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[142]" valueReference="531" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[143]" valueReference="532" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[144]" valueReference="533" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[145]" valueReference="534" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[146]" valueReference="535" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[147]" valueReference="536" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[148]" valueReference="537" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[149]" valueReference="538" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[150]" valueReference="539" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[151]" valueReference="540" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[152]" valueReference="541" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[153]" valueReference="542" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[154]" valueReference="543" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[155]" valueReference="544" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[156]" valueReference="545" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[157]" valueReference="546" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[158]" valueReference="547" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[159]" valueReference="548" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[160]" valueReference="549" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[161]" valueReference="550" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[162]" valueReference="551" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[163]" valueReference="552" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[164]" valueReference="553" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[165]" valueReference="554" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[166]" valueReference="555" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[167]" valueReference="556" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[168]" valueReference="557" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[169]" valueReference="558" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[170]" valueReference="559" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[171]" valueReference="560" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[172]" valueReference="561" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[173]" valueReference="562" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[174]" valueReference="563" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[175]" valueReference="564" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[176]" valueReference="565" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[177]" valueReference="566" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[178]" valueReference="567" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[179]" valueReference="568" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[180]" valueReference="569" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[181]" valueReference="570" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[182]" valueReference="571" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[183]" valueReference="572" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[184]" valueReference="573" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[185]" valueReference="574" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[186]" valueReference="575" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[187]" valueReference="576" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[188]" valueReference="577" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[189]" valueReference="578" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[190]" valueReference="579" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[191]" valueReference="580" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[192]" valueReference="581" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[1]" valueReference="582" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[2]" valueReference="583" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="5.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[3]" valueReference="584" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="11.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[4]" valueReference="585" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="16.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[5]" valueReference="586" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[6]" valueReference="587" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="28.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[7]" valueReference="588" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="33.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[8]" valueReference="589" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="39.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[9]" valueReference="590" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="45.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[10]" valueReference="591" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="50.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[11]" valueReference="592" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="56.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[12]" valueReference="593" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="61.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[13]" valueReference="594" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="67.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[14]" valueReference="595" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="73.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[15]" valueReference="596" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="78.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[16]" valueReference="597" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="84.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[17]" valueReference="598" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[18]" valueReference="599" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="95.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[19]" valueReference="600" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="101.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[20]" valueReference="601" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="106.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[21]" valueReference="602" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="112.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[22]" valueReference="603" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="118.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[23]" valueReference="604" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="123.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[24]" valueReference="605" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="129.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[25]" valueReference="606" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="135.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[26]" valueReference="607" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="140.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[27]" valueReference="608" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="146.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[28]" valueReference="609" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="151.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[29]" valueReference="610" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="157.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[30]" valueReference="611" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="163.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[31]" valueReference="612" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="168.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[32]" valueReference="613" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="174.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[33]" valueReference="614" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[34]" valueReference="615" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="185.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[35]" valueReference="616" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="191.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[36]" valueReference="617" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="196.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[37]" valueReference="618" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="202.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[38]" valueReference="619" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="208.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[39]" valueReference="620" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="213.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[40]" valueReference="621" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="219.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[41]" valueReference="622" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="225.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[42]" valueReference="623" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="230.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[43]" valueReference="624" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="236.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[44]" valueReference="625" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="241.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[45]" valueReference="626" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="247.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[46]" valueReference="627" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="253.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[47]" valueReference="628" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="258.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[48]" valueReference="629" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="264.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[49]" valueReference="630" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="270.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[50]" valueReference="631" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="275.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[51]" valueReference="632" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="281.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[52]" valueReference="633" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="286.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[53]" valueReference="634" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="292.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[54]" valueReference="635" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="298.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[55]" valueReference="636" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="303.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[56]" valueReference="637" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="309.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[57]" valueReference="638" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="315.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[58]" valueReference="639" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="320.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[59]" valueReference="640" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="326.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[60]" valueReference="641" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="331.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[61]" valueReference="642" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="337.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[62]" valueReference="643" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="343.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[63]" valueReference="644" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="348.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[64]" valueReference="645" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="354.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[65]" valueReference="646" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[66]" valueReference="647" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="5.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[67]" valueReference="648" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="11.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[68]" valueReference="649" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="16.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[69]" valueReference="650" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[70]" valueReference="651" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="28.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[71]" valueReference="652" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="33.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[72]" valueReference="653" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="39.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[73]" valueReference="654" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="45.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[74]" valueReference="655" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="50.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[75]" valueReference="656" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="56.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[76]" valueReference="657" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="61.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[77]" valueReference="658" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="67.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[78]" valueReference="659" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="73.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[79]" valueReference="660" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="78.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[80]" valueReference="661" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="84.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[81]" valueReference="662" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[82]" valueReference="663" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="95.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[83]" valueReference="664" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="101.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[84]" valueReference="665" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="106.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[85]" valueReference="666" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="112.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[86]" valueReference="667" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="118.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[87]" valueReference="668" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="123.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[88]" valueReference="669" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="129.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[89]" valueReference="670" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="135.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[90]" valueReference="671" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="140.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[91]" valueReference="672" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="146.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[92]" valueReference="673" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="151.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[93]" valueReference="674" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="157.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[94]" valueReference="675" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="163.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[95]" valueReference="676" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="168.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[96]" valueReference="677" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="174.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[97]" valueReference="678" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[98]" valueReference="679" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="185.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[99]" valueReference="680" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="191.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[100]" valueReference="681" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="196.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[101]" valueReference="682" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="202.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[102]" valueReference="683" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="208.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[103]" valueReference="684" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="213.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[104]" valueReference="685" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="219.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[105]" valueReference="686" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="225.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[106]" valueReference="687" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="230.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[107]" valueReference="688" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="236.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[108]" valueReference="689" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="241.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[109]" valueReference="690" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="247.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[110]" valueReference="691" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="253.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[111]" valueReference="692" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="258.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[112]" valueReference="693" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="264.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[113]" valueReference="694" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="270.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[114]" valueReference="695" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="275.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[115]" valueReference="696" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="281.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[116]" valueReference="697" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="286.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[117]" valueReference="698" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="292.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[118]" valueReference="699" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="298.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[119]" valueReference="700" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="303.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[120]" valueReference="701" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="309.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[121]" valueReference="702" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="315.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[122]" valueReference="703" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="320.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[123]" valueReference="704" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="326.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[124]" valueReference="705" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="331.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[125]" valueReference="706" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="337.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[126]" valueReference="707" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="343.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[127]" valueReference="708" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="348.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[128]" valueReference="709" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="354.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[129]" valueReference="710" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[130]" valueReference="711" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="5.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[131]" valueReference="712" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="11.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[132]" valueReference="713" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="16.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[133]" valueReference="714" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[134]" valueReference="715" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="28.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[135]" valueReference="716" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="33.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[136]" valueReference="717" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="39.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[137]" valueReference="718" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="45.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[138]" valueReference="719" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="50.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[139]" valueReference="720" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="56.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[140]" valueReference="721" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="61.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[141]" valueReference="722" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="67.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[142]" valueReference="723" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="73.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[143]" valueReference="724" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="78.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[144]" valueReference="725" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="84.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[145]" valueReference="726" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[146]" valueReference="727" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="95.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[147]" valueReference="728" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="101.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[148]" valueReference="729" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="106.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[149]" valueReference="730" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="112.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[150]" valueReference="731" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="118.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[151]" valueReference="732" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="123.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[152]" valueReference="733" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="129.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[153]" valueReference="734" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="135.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[154]" valueReference="735" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="140.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[155]" valueReference="736" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="146.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[156]" valueReference="737" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="151.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[157]" valueReference="738" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="157.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[158]" valueReference="739" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="163.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[159]" valueReference="740" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="168.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[160]" valueReference="741" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="174.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[161]" valueReference="742" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[162]" valueReference="743" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="185.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[163]" valueReference="744" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="191.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[164]" valueReference="745" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="196.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[165]" valueReference="746" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="202.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[166]" valueReference="747" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="208.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[167]" valueReference="748" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="213.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[168]" valueReference="749" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="219.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[169]" valueReference="750" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="225.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[170]" valueReference="751" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="230.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[171]" valueReference="752" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="236.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[172]" valueReference="753" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="241.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[173]" valueReference="754" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="247.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[174]" valueReference="755" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="253.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[175]" valueReference="756" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="258.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[176]" valueReference="757" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="264.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[177]" valueReference="758" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="270.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[178]" valueReference="759" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="275.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[179]" valueReference="760" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="281.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[180]" valueReference="761" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="286.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[181]" valueReference="762" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="292.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[182]" valueReference="763" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="298.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[183]" valueReference="764" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="303.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[184]" valueReference="765" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="309.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[185]" valueReference="766" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="315.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[186]" valueReference="767" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="320.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[187]" valueReference="768" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="326.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[188]" valueReference="769" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="331.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[189]" valueReference="770" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="337.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[190]" valueReference="771" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="343.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[191]" valueReference="772" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="348.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[192]" valueReference="773" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="354.375"/>
    </ScalarVariable>
    <ScalarVariable name="left_lower_roller_force_x" valueReference="774" description="force of the strip on the left lower roller, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left_lower_roller_force_y" valueReference="775" description="force of the strip on the left lower roller, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_lower_roller_force_x" valueReference="776" description="force of the strip on the right lower roller, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_lower_roller_force_y" valueReference="777" description="force of the strip on the right lower roller, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="upper_roller_force_x" valueReference="778" description="force of the strip on the upper roller, x component (its y component is clamping_force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="entry_guide_force" valueReference="779" description="force of the strip on the entry guide (its left end held at its height), upward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guide_force" valueReference="780" description="force of the strip on the grip across the draw (its right end held at its height), upward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="upper_roller_travel" valueReference="781" description="travel of the upper roller downward: bead_displacement, or what blank_holder_force pressed it to" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="left_lower_roller_rotation" valueReference="782" description="turn of the left lower roller, counter-clockwise (0 with roller_mode = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="upper_roller_rotation" valueReference="783" description="turn of the upper roller, counter-clockwise (0 with roller_mode = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="right_lower_roller_rotation" valueReference="784" description="turn of the right lower roller, counter-clockwise (0 with roller_mode = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="max_wear_depth" valueReference="785" description="largest wear depth over all roller nodes, whatever the stations" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="max_penetration" valueReference="786" description="largest penetration of a roller node" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="newton_iterations" valueReference="787" description="Newton iterations of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="increments" valueReference="788" description="internal increments of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="converged" valueReference="789" description="the last step converged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="mu0" valueReference="790" description="friction coefficient of the virgin surface" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.144"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a1" valueReference="791" description="mu(alpha) coefficient of alpha^1: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="-6.66e-10"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a2" valueReference="792" description="mu(alpha) coefficient of alpha^2: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a3" valueReference="793" description="mu(alpha) coefficient of alpha^3: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a4" valueReference="794" description="mu(alpha) coefficient of alpha^4: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a5" valueReference="795" description="mu(alpha) coefficient of alpha^5: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="796" description="0: alpha = accumulated slip, 1: alpha = frictional work density" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="K_over_H" valueReference="797" description="Archard wear coefficient over hardness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" start="1.56e-14"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_normal" valueReference="798" description="normal penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="1000000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_tangential" valueReference="799" description="tangential penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="20000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="800" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="210000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="801" description="Poisson&apos;s ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_k" valueReference="802" description="sigma_y = k (eps0 + eps_p)^n: k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="536000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_eps0" valueReference="803" description="sigma_y = k (eps0 + eps_p)^n: eps0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0033"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_n" valueReference="804" description="sigma_y = k (eps0 + eps_p)^n: n" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.21"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="805" description="out-of-plane width that turns forces per unit thickness into newtons" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_refinement" valueReference="806" description="element subdivision factor of the meshes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_increment" valueReference="807" description="largest internal increment of the load parameter (time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_travel_increment" valueReference="808" description="largest change of a displacement input per internal increment, 0 for none: a step that drives further is cut into equal increments within it, so coarser communication steps give the answers of steps of this size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_increments_per_step" valueReference="809" description="a step needing more internal increments returns fmi2Discard (bounded work per doStep)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="newton_tolerance" valueReference="810" description="relative residual tolerance of Newton&apos;s method" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_discretization" valueReference="811" description="0: node-to-segment (the report&apos;s method), 1: segment-to-segment mortar" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller_mode" valueReference="812" description="the rollers are locked (the report) or each turns freely about its axis: 0 (fixed), 1 (free)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bead_control" valueReference="813" description="the upper roller is driven by bead_displacement or pressed by blank_holder_force: 0 (displacement), 1 (force)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="814" description="stroke number: raising it starts a new workpiece in its initial state on the worn tools (their wear and alpha carried over); the other inputs then start again from zero" causality="input" variability="discrete">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_per_simulated_stroke" valueReference="815" description="strokes each simulated stroke stands for: its wear is multiplied by this (alpha, and so mu, is not)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="update_tool_geometry" valueReference="816" description="between strokes the rigid tools&apos; surfaces move inward by their wear depth along their normals, so that the pressure and the wear redistribute" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_done" valueReference="817" description="strokes finished on the tools: simulated strokes finished (by raising stroke) times strokes_per_simulated_stroke" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="max_thinning" valueReference="818" description="largest thinning of the workpiece, 1 - current/initial length of its through-thickness material lines; past 1 - exp(-hardening_n) (plane-strain necking) a step logs a warning" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="max_plastic_strain" valueReference="819" description="largest equivalent plastic strain in the workpiece" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[1]" valueReference="820" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[2]" valueReference="821" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[3]" valueReference="822" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[4]" valueReference="823" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[5]" valueReference="824" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[6]" valueReference="825" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[7]" valueReference="826" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[8]" valueReference="827" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[9]" valueReference="828" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[10]" valueReference="829" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[11]" valueReference="830" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[12]" valueReference="831" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[13]" valueReference="832" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[14]" valueReference="833" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[15]" valueReference="834" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[16]" valueReference="835" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[17]" valueReference="836" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[18]" valueReference="837" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[19]" valueReference="838" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[20]" valueReference="839" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[21]" valueReference="840" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[22]" valueReference="841" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[23]" valueReference="842" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[24]" valueReference="843" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[25]" valueReference="844" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[26]" valueReference="845" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[27]" valueReference="846" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[28]" valueReference="847" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[29]" valueReference="848" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[30]" valueReference="849" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[31]" valueReference="850" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[32]" valueReference="851" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[33]" valueReference="852" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[34]" valueReference="853" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[35]" valueReference="854" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[36]" valueReference="855" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[37]" valueReference="856" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[38]" valueReference="857" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[39]" valueReference="858" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[40]" valueReference="859" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[41]" valueReference="860" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[42]" valueReference="861" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[43]" valueReference="862" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[44]" valueReference="863" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[45]" valueReference="864" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[46]" valueReference="865" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[47]" valueReference="866" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[48]" valueReference="867" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[49]" valueReference="868" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[50]" valueReference="869" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[51]" valueReference="870" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[52]" valueReference="871" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[53]" valueReference="872" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[54]" valueReference="873" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[55]" valueReference="874" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[56]" valueReference="875" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[57]" valueReference="876" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[58]" valueReference="877" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[59]" valueReference="878" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[60]" valueReference="879" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[61]" valueReference="880" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[62]" valueReference="881" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[63]" valueReference="882" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[64]" valueReference="883" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[65]" valueReference="884" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[66]" valueReference="885" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[67]" valueReference="886" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[68]" valueReference="887" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[69]" valueReference="888" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[70]" valueReference="889" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[71]" valueReference="890" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[72]" valueReference="891" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[73]" valueReference="892" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[74]" valueReference="893" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[75]" valueReference="894" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[76]" valueReference="895" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[77]" valueReference="896" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[78]" valueReference="897" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[79]" valueReference="898" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[80]" valueReference="899" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[81]" valueReference="900" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[82]" valueReference="901" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[83]" valueReference="902" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[84]" valueReference="903" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[85]" valueReference="904" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[86]" valueReference="905" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[87]" valueReference="906" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[88]" valueReference="907" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[89]" valueReference="908" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[90]" valueReference="909" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[91]" valueReference="910" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[92]" valueReference="911" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[93]" valueReference="912" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[94]" valueReference="913" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[95]" valueReference="914" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[96]" valueReference="915" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[97]" valueReference="916" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[98]" valueReference="917" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[99]" valueReference="918" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[100]" valueReference="919" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[101]" valueReference="920" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[102]" valueReference="921" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[103]" valueReference="922" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[104]" valueReference="923" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[105]" valueReference="924" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[106]" valueReference="925" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[107]" valueReference="926" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[108]" valueReference="927" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[109]" valueReference="928" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[110]" valueReference="929" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[111]" valueReference="930" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[112]" valueReference="931" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[113]" valueReference="932" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[114]" valueReference="933" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[115]" valueReference="934" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[116]" valueReference="935" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[117]" valueReference="936" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[118]" valueReference="937" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[119]" valueReference="938" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[120]" valueReference="939" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[121]" valueReference="940" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[122]" valueReference="941" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[123]" valueReference="942" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[124]" valueReference="943" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[125]" valueReference="944" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[126]" valueReference="945" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[127]" valueReference="946" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[128]" valueReference="947" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[129]" valueReference="948" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[130]" valueReference="949" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[131]" valueReference="950" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[132]" valueReference="951" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[133]" valueReference="952" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[134]" valueReference="953" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[135]" valueReference="954" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[136]" valueReference="955" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[137]" valueReference="956" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[138]" valueReference="957" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[139]" valueReference="958" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[140]" valueReference="959" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[141]" valueReference="960" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[142]" valueReference="961" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[143]" valueReference="962" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[144]" valueReference="963" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[145]" valueReference="964" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[146]" valueReference="965" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[147]" valueReference="966" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[148]" valueReference="967" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[149]" valueReference="968" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[150]" valueReference="969" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[151]" valueReference="970" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[152]" valueReference="971" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[153]" valueReference="972" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[154]" valueReference="973" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[155]" valueReference="974" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[156]" valueReference="975" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[157]" valueReference="976" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[158]" valueReference="977" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[159]" valueReference="978" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[160]" valueReference="979" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[161]" valueReference="980" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[162]" valueReference="981" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[163]" valueReference="982" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[164]" valueReference="983" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[165]" valueReference="984" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[166]" valueReference="985" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[167]" valueReference="986" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[168]" valueReference="987" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[169]" valueReference="988" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[170]" valueReference="989" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[171]" valueReference="990" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[172]" valueReference="991" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[173]" valueReference="992" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[174]" valueReference="993" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[175]" valueReference="994" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[176]" valueReference="995" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[177]" valueReference="996" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[178]" valueReference="997" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[179]" valueReference="998" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[180]" valueReference="999" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[181]" valueReference="1000" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[182]" valueReference="1001" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[183]" valueReference="1002" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[184]" valueReference="1003" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[185]" valueReference="1004" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[186]" valueReference="1005" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[187]" valueReference="1006" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[188]" valueReference="1007" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[189]" valueReference="1008" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[190]" valueReference="1009" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[191]" valueReference="1010" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[192]" valueReference="1011" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="threads" valueReference="1012" description="threads of each step&apos;s element and contact kernels, 0 for all the cores the process may use; the answers are the same bit for bit for any number: set 1 where a study runs one FMU per core" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="256" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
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
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
