<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wearsim bending under tension" guid="{d8708e1c-6752-9b9a-c66d-30f055770521}" description="Report 3.2: a strip pressed by a deformable blank holder on a rigid die and pulled over its corner radius, with mu(alpha) friction and Archard wear on die and blank holder" generationTool="wearsim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="BendingUnderTension" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.05" stepSize="0.0033333333333333335"/>
  <ModelVariables>
    <ScalarVariable name="tool_displacement" valueReference="0" description="displacement of the strip&apos;s pulled end (down over the die corner; along the strip for the straight variant)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_force" valueReference="1" description="blank holder force pressing the strip on the die&apos;s flat" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulling_reaction" valueReference="2" description="force on the pulled end of the strip (F2 over the corner, F3 straight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mu_avg" valueReference="3" description="sum |t_T| A / sum t_N A over the tool nodes in contact" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[1]" valueReference="4" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[2]" valueReference="5" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[3]" valueReference="6" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[4]" valueReference="7" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[5]" valueReference="8" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[6]" valueReference="9" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[7]" valueReference="10" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[8]" valueReference="11" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[9]" valueReference="12" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[10]" valueReference="13" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[11]" valueReference="14" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[12]" valueReference="15" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[13]" valueReference="16" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[14]" valueReference="17" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[15]" valueReference="18" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[16]" valueReference="19" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[17]" valueReference="20" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[18]" valueReference="21" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[19]" valueReference="22" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[20]" valueReference="23" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[21]" valueReference="24" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[22]" valueReference="25" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[23]" valueReference="26" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[24]" valueReference="27" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[25]" valueReference="28" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[26]" valueReference="29" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[27]" valueReference="30" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[28]" valueReference="31" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[29]" valueReference="32" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[30]" valueReference="33" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[31]" valueReference="34" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[32]" valueReference="35" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[33]" valueReference="36" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[34]" valueReference="37" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[35]" valueReference="38" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[36]" valueReference="39" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[37]" valueReference="40" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[38]" valueReference="41" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[39]" valueReference="42" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[40]" valueReference="43" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[41]" valueReference="44" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[42]" valueReference="45" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[43]" valueReference="46" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[44]" valueReference="47" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[45]" valueReference="48" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[46]" valueReference="49" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[47]" valueReference="50" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[48]" valueReference="51" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[49]" valueReference="52" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[50]" valueReference="53" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[51]" valueReference="54" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[52]" valueReference="55" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[53]" valueReference="56" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[54]" valueReference="57" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[55]" valueReference="58" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[56]" valueReference="59" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[57]" valueReference="60" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[58]" valueReference="61" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[59]" valueReference="62" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[60]" valueReference="63" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[61]" valueReference="64" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[62]" valueReference="65" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[63]" valueReference="66" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[64]" valueReference="67" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[65]" valueReference="68" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[66]" valueReference="69" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[67]" valueReference="70" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[68]" valueReference="71" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[69]" valueReference="72" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[70]" valueReference="73" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[71]" valueReference="74" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[72]" valueReference="75" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[73]" valueReference="76" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[74]" valueReference="77" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[75]" valueReference="78" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[76]" valueReference="79" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[77]" valueReference="80" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[78]" valueReference="81" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[79]" valueReference="82" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[80]" valueReference="83" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[81]" valueReference="84" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[82]" valueReference="85" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[83]" valueReference="86" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[84]" valueReference="87" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[85]" valueReference="88" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[86]" valueReference="89" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[87]" valueReference="90" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[88]" valueReference="91" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[89]" valueReference="92" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[90]" valueReference="93" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[91]" valueReference="94" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[92]" valueReference="95" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[93]" valueReference="96" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[94]" valueReference="97" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[95]" valueReference="98" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[96]" valueReference="99" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[97]" valueReference="100" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[98]" valueReference="101" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[99]" valueReference="102" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[100]" valueReference="103" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[101]" valueReference="104" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[102]" valueReference="105" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[103]" valueReference="106" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[104]" valueReference="107" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[105]" valueReference="108" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[106]" valueReference="109" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[107]" valueReference="110" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[108]" valueReference="111" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[109]" valueReference="112" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[110]" valueReference="113" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[111]" valueReference="114" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[112]" valueReference="115" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[113]" valueReference="116" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[114]" valueReference="117" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[115]" valueReference="118" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[116]" valueReference="119" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[117]" valueReference="120" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[118]" valueReference="121" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[119]" valueReference="122" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[120]" valueReference="123" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[121]" valueReference="124" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[122]" valueReference="125" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[123]" valueReference="126" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[124]" valueReference="127" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[125]" valueReference="128" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[126]" valueReference="129" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[127]" valueReference="130" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[128]" valueReference="131" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[129]" valueReference="132" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[130]" valueReference="133" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[131]" valueReference="134" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[132]" valueReference="135" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[133]" valueReference="136" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[134]" valueReference="137" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[135]" valueReference="138" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[136]" valueReference="139" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[137]" valueReference="140" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[138]" valueReference="141" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[139]" valueReference="142" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[140]" valueReference="143" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[141]" valueReference="144" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[142]" valueReference="145" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[143]" valueReference="146" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[144]" valueReference="147" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[145]" valueReference="148" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[146]" valueReference="149" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[147]" valueReference="150" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[148]" valueReference="151" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[149]" valueReference="152" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[150]" valueReference="153" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[151]" valueReference="154" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[152]" valueReference="155" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[153]" valueReference="156" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[154]" valueReference="157" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[155]" valueReference="158" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[156]" valueReference="159" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[157]" valueReference="160" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[158]" valueReference="161" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[159]" valueReference="162" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[160]" valueReference="163" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[161]" valueReference="164" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[162]" valueReference="165" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[163]" valueReference="166" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[164]" valueReference="167" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[165]" valueReference="168" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[166]" valueReference="169" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[167]" valueReference="170" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[168]" valueReference="171" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[169]" valueReference="172" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[170]" valueReference="173" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[171]" valueReference="174" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[172]" valueReference="175" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[173]" valueReference="176" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[174]" valueReference="177" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[175]" valueReference="178" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[176]" valueReference="179" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[177]" valueReference="180" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[178]" valueReference="181" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[179]" valueReference="182" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[180]" valueReference="183" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[181]" valueReference="184" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[182]" valueReference="185" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[183]" valueReference="186" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[184]" valueReference="187" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[185]" valueReference="188" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[186]" valueReference="189" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[187]" valueReference="190" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[188]" valueReference="191" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[189]" valueReference="192" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[190]" valueReference="193" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[191]" valueReference="194" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[192]" valueReference="195" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[193]" valueReference="196" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[194]" valueReference="197" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[195]" valueReference="198" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[196]" valueReference="199" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[197]" valueReference="200" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[198]" valueReference="201" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[199]" valueReference="202" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[200]" valueReference="203" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[201]" valueReference="204" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[202]" valueReference="205" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[203]" valueReference="206" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[204]" valueReference="207" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[205]" valueReference="208" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[206]" valueReference="209" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[207]" valueReference="210" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[208]" valueReference="211" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[209]" valueReference="212" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[210]" valueReference="213" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[211]" valueReference="214" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[212]" valueReference="215" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[213]" valueReference="216" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[214]" valueReference="217" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[215]" valueReference="218" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[216]" valueReference="219" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[217]" valueReference="220" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[218]" valueReference="221" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[219]" valueReference="222" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[220]" valueReference="223" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[221]" valueReference="224" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[222]" valueReference="225" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[223]" valueReference="226" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[224]" valueReference="227" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[225]" valueReference="228" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[226]" valueReference="229" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[227]" valueReference="230" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[228]" valueReference="231" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[229]" valueReference="232" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[230]" valueReference="233" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[231]" valueReference="234" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[232]" valueReference="235" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[233]" valueReference="236" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[234]" valueReference="237" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[235]" valueReference="238" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[236]" valueReference="239" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[237]" valueReference="240" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[238]" valueReference="241" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[239]" valueReference="242" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[240]" valueReference="243" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[241]" valueReference="244" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[242]" valueReference="245" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[243]" valueReference="246" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[244]" valueReference="247" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[245]" valueReference="248" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[246]" valueReference="249" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[247]" valueReference="250" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[248]" valueReference="251" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[249]" valueReference="252" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[250]" valueReference="253" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[251]" valueReference="254" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[252]" valueReference="255" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[253]" valueReference="256" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[254]" valueReference="257" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[255]" valueReference="258" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[256]" valueReference="259" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[257]" valueReference="260" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[258]" valueReference="261" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[259]" valueReference="262" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[260]" valueReference="263" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[261]" valueReference="264" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[262]" valueReference="265" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[263]" valueReference="266" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[264]" valueReference="267" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[265]" valueReference="268" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[266]" valueReference="269" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[267]" valueReference="270" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[268]" valueReference="271" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[269]" valueReference="272" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[270]" valueReference="273" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[271]" valueReference="274" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[272]" valueReference="275" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[273]" valueReference="276" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[274]" valueReference="277" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[275]" valueReference="278" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[276]" valueReference="279" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[277]" valueReference="280" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[278]" valueReference="281" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[279]" valueReference="282" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[280]" valueReference="283" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[281]" valueReference="284" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[282]" valueReference="285" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[283]" valueReference="286" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[284]" valueReference="287" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[285]" valueReference="288" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[286]" valueReference="289" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[287]" valueReference="290" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[288]" valueReference="291" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[289]" valueReference="292" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[290]" valueReference="293" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[291]" valueReference="294" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[292]" valueReference="295" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[293]" valueReference="296" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[294]" valueReference="297" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[295]" valueReference="298" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[296]" valueReference="299" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[297]" valueReference="300" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[298]" valueReference="301" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[299]" valueReference="302" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[300]" valueReference="303" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[301]" valueReference="304" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[302]" valueReference="305" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[303]" valueReference="306" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[304]" valueReference="307" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[305]" valueReference="308" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[306]" valueReference="309" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[307]" valueReference="310" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[308]" valueReference="311" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[309]" valueReference="312" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[310]" valueReference="313" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[311]" valueReference="314" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[312]" valueReference="315" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[313]" valueReference="316" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[314]" valueReference="317" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[315]" valueReference="318" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[316]" valueReference="319" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[317]" valueReference="320" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[318]" valueReference="321" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[319]" valueReference="322" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[320]" valueReference="323" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[321]" valueReference="324" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[322]" valueReference="325" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[323]" valueReference="326" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[1]" valueReference="327" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[2]" valueReference="328" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[3]" valueReference="329" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[4]" valueReference="330" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[5]" valueReference="331" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[6]" valueReference="332" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[7]" valueReference="333" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[8]" valueReference="334" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[9]" valueReference="335" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[10]" valueReference="336" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[11]" valueReference="337" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[12]" valueReference="338" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[13]" valueReference="339" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[14]" valueReference="340" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[15]" valueReference="341" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[16]" valueReference="342" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[17]" valueReference="343" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[18]" valueReference="344" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[19]" valueReference="345" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[20]" valueReference="346" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[21]" valueReference="347" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[22]" valueReference="348" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[23]" valueReference="349" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[24]" valueReference="350" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[25]" valueReference="351" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[26]" valueReference="352" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[27]" valueReference="353" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[28]" valueReference="354" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[29]" valueReference="355" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[30]" valueReference="356" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[31]" valueReference="357" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[32]" valueReference="358" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[33]" valueReference="359" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[34]" valueReference="360" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[35]" valueReference="361" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[36]" valueReference="362" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[37]" valueReference="363" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[38]" valueReference="364" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[39]" valueReference="365" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[40]" valueReference="366" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[41]" valueReference="367" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[42]" valueReference="368" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[43]" valueReference="369" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[44]" valueReference="370" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[45]" valueReference="371" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[46]" valueReference="372" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[47]" valueReference="373" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[48]" valueReference="374" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[49]" valueReference="375" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[50]" valueReference="376" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[51]" valueReference="377" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[52]" valueReference="378" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[53]" valueReference="379" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[54]" valueReference="380" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[55]" valueReference="381" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[56]" valueReference="382" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[57]" valueReference="383" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[58]" valueReference="384" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[59]" valueReference="385" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[60]" valueReference="386" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[61]" valueReference="387" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[62]" valueReference="388" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[63]" valueReference="389" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[64]" valueReference="390" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[65]" valueReference="391" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[66]" valueReference="392" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[67]" valueReference="393" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[68]" valueReference="394" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[69]" valueReference="395" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[70]" valueReference="396" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[71]" valueReference="397" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[72]" valueReference="398" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[73]" valueReference="399" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[74]" valueReference="400" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[75]" valueReference="401" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[76]" valueReference="402" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[77]" valueReference="403" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[78]" valueReference="404" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[79]" valueReference="405" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[80]" valueReference="406" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[81]" valueReference="407" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[82]" valueReference="408" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[83]" valueReference="409" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[84]" valueReference="410" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[85]" valueReference="411" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[86]" valueReference="412" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[87]" valueReference="413" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[88]" valueReference="414" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[89]" valueReference="415" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[90]" valueReference="416" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[91]" valueReference="417" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[92]" valueReference="418" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[93]" valueReference="419" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[94]" valueReference="420" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[95]" valueReference="421" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[96]" valueReference="422" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[97]" valueReference="423" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[98]" valueReference="424" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[99]" valueReference="425" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[100]" valueReference="426" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[101]" valueReference="427" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[102]" valueReference="428" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[103]" valueReference="429" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[104]" valueReference="430" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[105]" valueReference="431" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[106]" valueReference="432" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[107]" valueReference="433" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[108]" valueReference="434" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[109]" valueReference="435" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[110]" valueReference="436" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[111]" valueReference="437" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[112]" valueReference="438" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[113]" valueReference="439" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[114]" valueReference="440" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[115]" valueReference="441" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[116]" valueReference="442" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[117]" valueReference="443" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[118]" valueReference="444" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[119]" valueReference="445" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[120]" valueReference="446" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[121]" valueReference="447" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[122]" valueReference="448" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[123]" valueReference="449" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[124]" valueReference="450" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[125]" valueReference="451" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[126]" valueReference="452" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[127]" valueReference="453" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[128]" valueReference="454" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[129]" valueReference="455" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[130]" valueReference="456" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[131]" valueReference="457" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[132]" valueReference="458" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[133]" valueReference="459" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[134]" valueReference="460" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[135]" valueReference="461" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[136]" valueReference="462" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[137]" valueReference="463" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[138]" valueReference="464" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[139]" valueReference="465" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[140]" valueReference="466" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[141]" valueReference="467" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[142]" valueReference="468" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[143]" valueReference="469" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[144]" valueReference="470" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[145]" valueReference="471" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[146]" valueReference="472" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[147]" valueReference="473" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[148]" valueReference="474" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[149]" valueReference="475" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[150]" valueReference="476" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[151]" valueReference="477" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[152]" valueReference="478" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[153]" valueReference="479" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[154]" valueReference="480" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[155]" valueReference="481" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[156]" valueReference="482" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[157]" valueReference="483" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[158]" valueReference="484" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[159]" valueReference="485" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[160]" valueReference="486" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[161]" valueReference="487" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[162]" valueReference="488" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[163]" valueReference="489" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[164]" valueReference="490" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[165]" valueReference="491" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[166]" valueReference="492" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[167]" valueReference="493" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[168]" valueReference="494" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[169]" valueReference="495" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[170]" valueReference="496" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[171]" valueReference="497" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[172]" valueReference="498" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[173]" valueReference="499" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[174]" valueReference="500" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[175]" valueReference="501" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[176]" valueReference="502" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[177]" valueReference="503" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[178]" valueReference="504" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[179]" valueReference="505" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[180]" valueReference="506" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[181]" valueReference="507" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[182]" valueReference="508" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[183]" valueReference="509" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[184]" valueReference="510" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[185]" valueReference="511" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[186]" valueReference="512" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[187]" valueReference="513" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[188]" valueReference="514" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[189]" valueReference="515" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[190]" valueReference="516" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[191]" valueReference="517" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[192]" valueReference="518" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[193]" valueReference="519" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[194]" valueReference="520" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[195]" valueReference="521" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[196]" valueReference="522" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[197]" valueReference="523" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[198]" valueReference="524" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[199]" valueReference="525" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[200]" valueReference="526" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[201]" valueReference="527" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[202]" valueReference="528" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[203]" valueReference="529" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[204]" valueReference="530" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[205]" valueReference="531" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[206]" valueReference="532" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[207]" valueReference="533" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[208]" valueReference="534" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[209]" valueReference="535" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[210]" valueReference="536" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[211]" valueReference="537" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[212]" valueReference="538" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[213]" valueReference="539" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[214]" valueReference="540" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[215]" valueReference="541" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[216]" valueReference="542" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[217]" valueReference="543" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[218]" valueReference="544" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[219]" valueReference="545" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[220]" valueReference="546" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[221]" valueReference="547" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[222]" valueReference="548" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[223]" valueReference="549" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[224]" valueReference="550" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[225]" valueReference="551" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[226]" valueReference="552" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[227]" valueReference="553" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[228]" valueReference="554" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[229]" valueReference="555" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[230]" valueReference="556" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[231]" valueReference="557" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[232]" valueReference="558" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[233]" valueReference="559" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[234]" valueReference="560" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[235]" valueReference="561" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[236]" valueReference="562" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[237]" valueReference="563" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[238]" valueReference="564" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[239]" valueReference="565" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[240]" valueReference="566" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[241]" valueReference="567" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[242]" valueReference="568" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[243]" valueReference="569" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[244]" valueReference="570" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[245]" valueReference="571" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[246]" valueReference="572" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[247]" valueReference="573" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[248]" valueReference="574" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[249]" valueReference="575" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[250]" valueReference="576" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[251]" valueReference="577" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[252]" valueReference="578" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[253]" valueReference="579" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[254]" valueReference="580" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[255]" valueReference="581" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[256]" valueReference="582" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[257]" valueReference="583" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[258]" valueReference="584" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[259]" valueReference="585" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[260]" valueReference="586" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[261]" valueReference="587" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[262]" valueReference="588" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[263]" valueReference="589" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[264]" valueReference="590" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[265]" valueReference="591" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[266]" valueReference="592" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[267]" valueReference="593" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[268]" valueReference="594" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[269]" valueReference="595" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[270]" valueReference="596" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[271]" valueReference="597" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[272]" valueReference="598" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[273]" valueReference="599" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[274]" valueReference="600" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[275]" valueReference="601" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[276]" valueReference="602" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[277]" valueReference="603" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[278]" valueReference="604" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[279]" valueReference="605" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[280]" valueReference="606" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[281]" valueReference="607" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[282]" valueReference="608" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[283]" valueReference="609" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[284]" valueReference="610" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[285]" valueReference="611" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[286]" valueReference="612" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[287]" valueReference="613" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[288]" valueReference="614" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[289]" valueReference="615" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[290]" valueReference="616" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[291]" valueReference="617" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[292]" valueReference="618" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[293]" valueReference="619" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[294]" valueReference="620" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[295]" valueReference="621" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[296]" valueReference="622" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[297]" valueReference="623" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[298]" valueReference="624" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[299]" valueReference="625" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[300]" valueReference="626" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[301]" valueReference="627" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[302]" valueReference="628" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[303]" valueReference="629" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[304]" valueReference="630" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[305]" valueReference="631" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[306]" valueReference="632" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[307]" valueReference="633" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[308]" valueReference="634" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[309]" valueReference="635" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[310]" valueReference="636" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[311]" valueReference="637" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[312]" valueReference="638" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[313]" valueReference="639" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[314]" valueReference="640" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[315]" valueReference="641" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[316]" valueReference="642" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[317]" valueReference="643" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[318]" valueReference="644" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[319]" valueReference="645" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[320]" valueReference="646" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[321]" valueReference="647" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[322]" valueReference="648" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[323]" valueReference="649" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[1]" valueReference="650" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[2]" valueReference="651" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="6.135884649154494e-5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[3]" valueReference="652" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0001227176929830891"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[4]" valueReference="653" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00018407653947463427"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[5]" valueReference="654" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0002454353859661792"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[6]" valueReference="655" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.000306794232457724"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[7]" valueReference="656" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00036815307894926837"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[8]" valueReference="657" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0004295119254408133"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[9]" valueReference="658" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0004908707719323577"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[10]" valueReference="659" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.000552229618423903"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[11]" valueReference="660" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0006135884649154474"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[12]" valueReference="661" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0006749473114069926"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[13]" valueReference="662" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.000736306157898537"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[14]" valueReference="663" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0007976650043900818"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[15]" valueReference="664" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0008590238508816267"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[16]" valueReference="665" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0009203826973731717"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[17]" valueReference="666" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0009817415438647165"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[18]" valueReference="667" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0010431003903562614"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[19]" valueReference="668" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0011044592368478056"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[20]" valueReference="669" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0011658180833393507"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[21]" valueReference="670" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0012271769298308952"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[22]" valueReference="671" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0012885357763224403"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[23]" valueReference="672" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001349894622813985"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[24]" valueReference="673" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0014112534693055295"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[25]" valueReference="674" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0014726123157970741"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[26]" valueReference="675" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001533971162288619"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[27]" valueReference="676" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001595330008780164"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[28]" valueReference="677" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0016566888552717084"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[29]" valueReference="678" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0017180477017632533"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[30]" valueReference="679" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001779406548254798"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[31]" valueReference="680" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001840765394746343"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[32]" valueReference="681" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0019021242412378874"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[33]" valueReference="682" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0019634830877294325"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[34]" valueReference="683" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.002024841934220977"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[35]" valueReference="684" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0020862007807125223"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[36]" valueReference="685" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0021475596272040667"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[37]" valueReference="686" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.002208918473695611"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[38]" valueReference="687" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.002270277320187156"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[39]" valueReference="688" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.002331636166678701"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[40]" valueReference="689" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.002392995013170246"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[41]" valueReference="690" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0024543538596617904"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[42]" valueReference="691" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0025157127061533353"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[43]" valueReference="692" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00257707155264488"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[44]" valueReference="693" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.002638430399136425"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[45]" valueReference="694" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0026997892456279704"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[46]" valueReference="695" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.002761148092119515"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[47]" valueReference="696" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0028225069386110585"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[48]" valueReference="697" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0028838657851026034"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[49]" valueReference="698" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0029452246315941483"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[50]" valueReference="699" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0030065834780856927"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[51]" valueReference="700" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0030679423245772385"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[52]" valueReference="701" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003129301171068783"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[53]" valueReference="702" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0031906600175603274"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[54]" valueReference="703" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0032520188640518728"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[55]" valueReference="704" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0033133777105434172"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[56]" valueReference="705" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003374736557034962"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[57]" valueReference="706" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0034360954035265075"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[58]" valueReference="707" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003497454250018052"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[59]" valueReference="708" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003558813096509596"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[60]" valueReference="709" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0036201719430011413"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[61]" valueReference="710" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0036815307894926858"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[62]" valueReference="711" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0037428896359842307"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[63]" valueReference="712" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0038042484824757747"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[64]" valueReference="713" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0038656073289673205"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[65]" valueReference="714" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003926966175458865"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[66]" valueReference="715" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00398832502195041"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[67]" valueReference="716" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004049683868441954"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[68]" valueReference="717" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004111042714933498"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[69]" valueReference="718" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0041724015614250445"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[70]" valueReference="719" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004233760407916588"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[71]" valueReference="720" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004295119254408133"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[72]" valueReference="721" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004356478100899678"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[73]" valueReference="722" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004417836947391222"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[74]" valueReference="723" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004479195793882768"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[75]" valueReference="724" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004540554640374312"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[76]" valueReference="725" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004601913486865856"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[77]" valueReference="726" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004663272333357401"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[78]" valueReference="727" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0047246311798489465"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[79]" valueReference="728" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004785990026340491"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[80]" valueReference="729" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004847348872832035"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[81]" valueReference="730" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00490870771932358"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[82]" valueReference="731" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004970066565815125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[83]" valueReference="732" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00503142541230667"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[84]" valueReference="733" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005092784258798215"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[85]" valueReference="734" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00515414310528976"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[86]" valueReference="735" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005215501951781304"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[87]" valueReference="736" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005276860798272849"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[88]" valueReference="737" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005338219644764394"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[89]" valueReference="738" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005399578491255939"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[90]" valueReference="739" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005460937337747483"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[91]" valueReference="740" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005522296184239028"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[92]" valueReference="741" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0055836550307305725"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[93]" valueReference="742" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005645013877222117"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[94]" valueReference="743" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005706372723713662"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[95]" valueReference="744" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005767731570205207"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[96]" valueReference="745" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005829090416696752"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[97]" valueReference="746" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0058904492631882965"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[98]" valueReference="747" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005951808109679841"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[99]" valueReference="748" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0060131669561713855"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[100]" valueReference="749" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006074525802662932"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[101]" valueReference="750" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006135884649154476"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[102]" valueReference="751" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006197243495646021"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[103]" valueReference="752" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006258602342137565"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[104]" valueReference="753" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0063199611886291095"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[105]" valueReference="754" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006381320035120656"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[106]" valueReference="755" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0064426788816122"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[107]" valueReference="756" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006504037728103745"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[108]" valueReference="757" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006565396574595289"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[109]" valueReference="758" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0066267554210868345"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[110]" valueReference="759" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00668811426757838"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[111]" valueReference="760" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006749473114069924"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[112]" valueReference="761" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006810831960561469"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[113]" valueReference="762" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006872190807053014"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[114]" valueReference="763" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0069335496535445585"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[115]" valueReference="764" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006994908500036104"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[116]" valueReference="765" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007056267346527648"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[117]" valueReference="766" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007117626193019193"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[118]" valueReference="767" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007178985039510738"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[119]" valueReference="768" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007240343886002283"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[120]" valueReference="769" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007301702732493827"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[121]" valueReference="770" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007363061578985372"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[122]" valueReference="771" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007424420425476918"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[123]" valueReference="772" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007485779271968462"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[124]" valueReference="773" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007547138118460007"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[125]" valueReference="774" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007608496964951551"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[126]" valueReference="775" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007669855811443097"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[127]" valueReference="776" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007731214657934642"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[128]" valueReference="777" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007792573504426186"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[129]" valueReference="778" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007853932350917732"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[130]" valueReference="779" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008099369276979435"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[131]" valueReference="780" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008344806203041136"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[132]" valueReference="781" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008590243129102839"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[133]" valueReference="782" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008835680055164542"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[134]" valueReference="783" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009081116981226245"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[135]" valueReference="784" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009326553907287947"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[136]" valueReference="785" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009571990833349649"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[137]" valueReference="786" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009817427759411352"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[138]" valueReference="787" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.010062864685473056"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[139]" valueReference="788" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01030830161153476"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[140]" valueReference="789" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.010553738537596462"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[141]" valueReference="790" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.010799175463658165"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[142]" valueReference="791" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011044612389719866"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[143]" valueReference="792" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01129004931578157"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[144]" valueReference="793" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011535486241843274"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[145]" valueReference="794" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011780923167904977"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[146]" valueReference="795" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012026360093966678"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[147]" valueReference="796" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012271797020028383"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[148]" valueReference="797" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012517233946090084"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[149]" valueReference="798" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012762670872151787"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[150]" valueReference="799" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01300810779821349"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[151]" valueReference="800" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013253544724275193"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[152]" valueReference="801" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013498981650336894"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[153]" valueReference="802" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013744418576398599"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[154]" valueReference="803" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013989855502460301"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[155]" valueReference="804" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.014235292428522004"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[156]" valueReference="805" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.014480729354583709"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[157]" valueReference="806" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.014726166280645412"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[158]" valueReference="807" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.014971603206707115"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[159]" valueReference="808" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01521704013276882"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[160]" valueReference="809" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01546247705883052"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[161]" valueReference="810" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.015707913984892224"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[162]" valueReference="811" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.015953350910953925"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[163]" valueReference="812" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01619878783701563"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[164]" valueReference="813" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.016444224763077334"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[165]" valueReference="814" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.016689661689139035"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[166]" valueReference="815" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.016935098615200737"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[167]" valueReference="816" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.017180535541262438"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[168]" valueReference="817" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.017425972467324136"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[169]" valueReference="818" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.017671409393385844"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[170]" valueReference="819" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.017916846319447545"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[171]" valueReference="820" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.018162283245509243"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[172]" valueReference="821" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.018407720171570944"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[173]" valueReference="822" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.018653157097632652"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[174]" valueReference="823" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01889859402369435"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[175]" valueReference="824" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01914403094975605"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[176]" valueReference="825" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019389467875817752"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[177]" valueReference="826" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019634904801879453"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[178]" valueReference="827" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019880341727941158"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[179]" valueReference="828" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02012577865400286"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[180]" valueReference="829" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02037121558006456"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[181]" valueReference="830" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.020616652506126265"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[182]" valueReference="831" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.020862089432187966"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[183]" valueReference="832" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.021107526358249667"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[184]" valueReference="833" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.021352963284311372"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[185]" valueReference="834" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.021598400210373073"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[186]" valueReference="835" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02184383713643477"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[187]" valueReference="836" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.022089274062496476"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[188]" valueReference="837" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02233471098855818"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[189]" valueReference="838" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.022580147914619878"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[190]" valueReference="839" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02282558484068158"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[191]" valueReference="840" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02307102176674328"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[192]" valueReference="841" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.023316458692804985"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[193]" valueReference="842" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.023561895618866686"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[194]" valueReference="843" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.023807332544928388"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[195]" valueReference="844" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02405276947099009"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[196]" valueReference="845" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.024298206397051793"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[197]" valueReference="846" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.024543643323113495"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[198]" valueReference="847" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.024789080249175196"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[199]" valueReference="848" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0250345171752369"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[200]" valueReference="849" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.025279954101298605"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[201]" valueReference="850" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.025525391027360306"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[202]" valueReference="851" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.025770827953422008"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[203]" valueReference="852" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026016264879483712"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[204]" valueReference="853" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026261701805545414"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[205]" valueReference="854" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026507138731607115"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[206]" valueReference="855" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02675257565766882"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[207]" valueReference="856" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026998012583730517"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[208]" valueReference="857" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027243449509792222"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[209]" valueReference="858" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02748888643585393"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[210]" valueReference="859" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027734323361915628"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[211]" valueReference="860" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027979760287977332"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[212]" valueReference="861" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.028225197214039034"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[213]" valueReference="862" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.028470634140100735"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[214]" valueReference="863" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02871607106616244"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[215]" valueReference="864" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02896150799222414"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[216]" valueReference="865" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.029206944918285845"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[217]" valueReference="866" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02945238184434755"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[218]" valueReference="867" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02969781877040925"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[219]" valueReference="868" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.029943255696470952"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[220]" valueReference="869" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.030188692622532654"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[221]" valueReference="870" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.030434129548594358"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[222]" valueReference="871" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03067956647465606"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[223]" valueReference="872" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03092500340071776"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[224]" valueReference="873" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03117044032677947"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[225]" valueReference="874" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.031415877252841166"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[226]" valueReference="875" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03166131417890287"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[227]" valueReference="876" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.031906751104964576"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[228]" valueReference="877" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03215218803102627"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[229]" valueReference="878" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03239762495708797"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[230]" valueReference="879" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03264306188314967"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[231]" valueReference="880" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03288849880921138"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[232]" valueReference="881" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03313393573527308"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[233]" valueReference="882" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03337937266133478"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[234]" valueReference="883" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.033624809587396484"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[235]" valueReference="884" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.033870246513458185"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[236]" valueReference="885" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03411568343951989"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[237]" valueReference="886" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03436112036558159"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[238]" valueReference="887" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03460655729164328"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[239]" valueReference="888" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03485199421770499"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[240]" valueReference="889" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0350974311437667"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[241]" valueReference="890" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0353428680698284"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[242]" valueReference="891" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0355883049958901"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[243]" valueReference="892" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0358337419219518"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[244]" valueReference="893" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.036079178848013496"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[245]" valueReference="894" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0363246157740752"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[246]" valueReference="895" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0365700527001369"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[247]" valueReference="896" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0368154896261986"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[248]" valueReference="897" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0370609265522603"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[249]" valueReference="898" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.037306363478322"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[250]" valueReference="899" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.037551800404383696"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[251]" valueReference="900" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0377972373304454"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[252]" valueReference="901" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0380426742565071"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[253]" valueReference="902" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0382881111825688"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[254]" valueReference="903" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03853354810863051"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[255]" valueReference="904" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.038778985034692216"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[256]" valueReference="905" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03902442196075391"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[257]" valueReference="906" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03926985888681561"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[258]" valueReference="907" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03951529581287731"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[259]" valueReference="908" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.039760732738939014"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[260]" valueReference="909" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.040006169665000715"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[261]" valueReference="910" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.040251606591062424"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[262]" valueReference="911" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04049704351712412"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[263]" valueReference="912" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.040742480443185826"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[264]" valueReference="913" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04098791736924753"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[265]" valueReference="914" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04123335429530923"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[266]" valueReference="915" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.041478791221370936"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[267]" valueReference="916" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04172422814743264"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[268]" valueReference="917" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04196966507349433"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[269]" valueReference="918" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04221510199955604"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[270]" valueReference="919" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04246053892561774"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[271]" valueReference="920" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04270597585167945"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[272]" valueReference="921" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04295141277774115"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[273]" valueReference="922" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04475342296545049"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[274]" valueReference="923" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04655543315315983"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[275]" valueReference="924" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04835744334086918"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[276]" valueReference="925" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05015945352857853"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[277]" valueReference="926" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05196146371628787"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[278]" valueReference="927" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05376347390399721"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[279]" valueReference="928" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05556548409170655"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[280]" valueReference="929" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0573674942794159"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[281]" valueReference="930" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.059169504467125246"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[282]" valueReference="931" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06097151465483459"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[283]" valueReference="932" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06277352484254393"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[284]" valueReference="933" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06457553503025328"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[285]" valueReference="934" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06637754521796262"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[286]" valueReference="935" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06817955540567196"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[287]" valueReference="936" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06998156559338131"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[288]" valueReference="937" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07178357578109065"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[289]" valueReference="938" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0735855859688"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[290]" valueReference="939" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07538759615650933"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[291]" valueReference="940" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07718960634421869"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[292]" valueReference="941" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07899161653192802"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[293]" valueReference="942" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08079362671963737"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[294]" valueReference="943" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08259563690734671"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[295]" valueReference="944" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08439764709505607"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[296]" valueReference="945" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08619965728276541"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[297]" valueReference="946" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08800166747047475"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[298]" valueReference="947" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08980367765818409"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[299]" valueReference="948" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09160568784589343"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[300]" valueReference="949" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09340769803360278"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[301]" valueReference="950" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09520970822131211"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[302]" valueReference="951" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09701171840902147"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[303]" valueReference="952" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0988137285967308"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[304]" valueReference="953" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.10061573878444016"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[305]" valueReference="954" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1024177489721495"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[306]" valueReference="955" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.10421975915985884"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[307]" valueReference="956" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.10602176934756818"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[308]" valueReference="957" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.10782377953527753"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[309]" valueReference="958" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.10962578972298685"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[310]" valueReference="959" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1114277999106962"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[311]" valueReference="960" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11322981009840553"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[312]" valueReference="961" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1150318202861149"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[313]" valueReference="962" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11683383047382426"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[314]" valueReference="963" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11863584066153358"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[315]" valueReference="964" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12043785084924294"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[316]" valueReference="965" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1222398610369523"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[317]" valueReference="966" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12404187122466162"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[318]" valueReference="967" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.125843881412371"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[319]" valueReference="968" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1276458916000803"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[320]" valueReference="969" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12944790178778964"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[321]" valueReference="970" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.13124991197549898"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[322]" valueReference="971" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.13305192216320832"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[323]" valueReference="972" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.13485393235091767"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[1]" valueReference="973" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[2]" valueReference="974" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[3]" valueReference="975" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[4]" valueReference="976" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[5]" valueReference="977" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[6]" valueReference="978" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[7]" valueReference="979" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[8]" valueReference="980" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[9]" valueReference="981" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[10]" valueReference="982" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[11]" valueReference="983" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[12]" valueReference="984" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[13]" valueReference="985" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[14]" valueReference="986" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[15]" valueReference="987" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[16]" valueReference="988" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[17]" valueReference="989" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[18]" valueReference="990" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[19]" valueReference="991" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[20]" valueReference="992" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[21]" valueReference="993" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[22]" valueReference="994" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[23]" valueReference="995" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[24]" valueReference="996" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[25]" valueReference="997" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[26]" valueReference="998" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[27]" valueReference="999" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[28]" valueReference="1000" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[29]" valueReference="1001" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[30]" valueReference="1002" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[31]" valueReference="1003" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[32]" valueReference="1004" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[33]" valueReference="1005" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[34]" valueReference="1006" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[35]" valueReference="1007" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[36]" valueReference="1008" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[37]" valueReference="1009" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[38]" valueReference="1010" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[39]" valueReference="1011" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[40]" valueReference="1012" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[41]" valueReference="1013" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[42]" valueReference="1014" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[43]" valueReference="1015" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[44]" valueReference="1016" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[45]" valueReference="1017" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[46]" valueReference="1018" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[47]" valueReference="1019" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[48]" valueReference="1020" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[49]" valueReference="1021" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[50]" valueReference="1022" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[51]" valueReference="1023" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[52]" valueReference="1024" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[53]" valueReference="1025" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[54]" valueReference="1026" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[55]" valueReference="1027" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[56]" valueReference="1028" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[57]" valueReference="1029" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[58]" valueReference="1030" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[59]" valueReference="1031" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[60]" valueReference="1032" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[61]" valueReference="1033" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[62]" valueReference="1034" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[63]" valueReference="1035" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[64]" valueReference="1036" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[65]" valueReference="1037" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[66]" valueReference="1038" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[67]" valueReference="1039" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[68]" valueReference="1040" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[69]" valueReference="1041" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[70]" valueReference="1042" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[1]" valueReference="1043" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.127"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[2]" valueReference="1044" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.12518840579710144"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[3]" valueReference="1045" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1233768115942029"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[4]" valueReference="1046" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.12156521739130435"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[5]" valueReference="1047" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.11975362318840578"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[6]" valueReference="1048" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.11794202898550725"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[7]" valueReference="1049" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1161304347826087"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[8]" valueReference="1050" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.11431884057971015"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[9]" valueReference="1051" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1125072463768116"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[10]" valueReference="1052" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.11069565217391304"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[11]" valueReference="1053" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1088840579710145"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[12]" valueReference="1054" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.10707246376811594"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[13]" valueReference="1055" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1052608695652174"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[14]" valueReference="1056" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.10344927536231885"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[15]" valueReference="1057" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1016376811594203"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[16]" valueReference="1058" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09982608695652173"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[17]" valueReference="1059" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09801449275362319"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[18]" valueReference="1060" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09620289855072463"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[19]" valueReference="1061" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09439130434782608"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[20]" valueReference="1062" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09257971014492752"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[21]" valueReference="1063" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09076811594202898"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[22]" valueReference="1064" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08895652173913042"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[23]" valueReference="1065" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08714492753623188"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[24]" valueReference="1066" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08533333333333332"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[25]" valueReference="1067" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08352173913043477"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[26]" valueReference="1068" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08171014492753623"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[27]" valueReference="1069" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07989855072463767"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[28]" valueReference="1070" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07808695652173911"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[29]" valueReference="1071" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07627536231884056"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[30]" valueReference="1072" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07446376811594202"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[31]" valueReference="1073" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07265217391304347"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[32]" valueReference="1074" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07084057971014492"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[33]" valueReference="1075" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06902898550724636"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[34]" valueReference="1076" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06721739130434781"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[35]" valueReference="1077" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06540579710144925"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[36]" valueReference="1078" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06359420289855071"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[37]" valueReference="1079" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06178260869565216"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[38]" valueReference="1080" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.05997101449275362"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[39]" valueReference="1081" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.058159420289855074"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[40]" valueReference="1082" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.05634782608695653"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[41]" valueReference="1083" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.054536231884057984"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[42]" valueReference="1084" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.05272463768115944"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[43]" valueReference="1085" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.050913043478260894"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[44]" valueReference="1086" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.04910144927536235"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[45]" valueReference="1087" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.047289855072463804"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[46]" valueReference="1088" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.04547826086956525"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[47]" valueReference="1089" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.043666666666666715"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[48]" valueReference="1090" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.04185507246376817"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[49]" valueReference="1091" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.040043478260869625"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[50]" valueReference="1092" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.03823188405797108"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[51]" valueReference="1093" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.036420289855072535"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[52]" valueReference="1094" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.03460869565217399"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[53]" valueReference="1095" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.032797101449275445"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[54]" valueReference="1096" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.030985507246376897"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[55]" valueReference="1097" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.029173913043478356"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[56]" valueReference="1098" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.02736231884057981"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[57]" valueReference="1099" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.025550724637681262"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[58]" valueReference="1100" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.02373913043478272"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[59]" valueReference="1101" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.021927536231884173"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[60]" valueReference="1102" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.020115942028985628"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[61]" valueReference="1103" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.018304347826087086"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[62]" valueReference="1104" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.01649275362318854"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[63]" valueReference="1105" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.014681159420289995"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[64]" valueReference="1106" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.01286956521739145"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[65]" valueReference="1107" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.011057971014492905"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[66]" valueReference="1108" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00924637681159436"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[67]" valueReference="1109" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.007434782608695816"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[68]" valueReference="1110" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00562318840579727"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[69]" valueReference="1111" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0038115942028987253"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[70]" valueReference="1112" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.002"/>
    </ScalarVariable>
    <ScalarVariable name="back_tension" valueReference="1113" description="tension of the strip between the blank holder and the corner (the friction of the flat section)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_normal_force" valueReference="1114" description="sum of the normal contact forces on the blank holder" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="max_wear_depth" valueReference="1115" description="largest wear depth over all tool nodes (die and blank holder), whatever the stations" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="max_penetration" valueReference="1116" description="largest penetration of a tool node" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="newton_iterations" valueReference="1117" description="Newton iterations of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="increments" valueReference="1118" description="internal increments of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="converged" valueReference="1119" description="the last step converged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="mu0" valueReference="1120" description="friction coefficient of the virgin surface" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.078"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a1" valueReference="1121" description="mu(alpha) coefficient of alpha^1: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="-6.66e-10"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a2" valueReference="1122" description="mu(alpha) coefficient of alpha^2: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a3" valueReference="1123" description="mu(alpha) coefficient of alpha^3: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a4" valueReference="1124" description="mu(alpha) coefficient of alpha^4: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a5" valueReference="1125" description="mu(alpha) coefficient of alpha^5: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="1126" description="0: alpha = accumulated slip, 1: alpha = frictional work density" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="K_over_H" valueReference="1127" description="Archard wear coefficient over hardness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" start="1.56e-14"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_normal" valueReference="1128" description="normal penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="1000000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_tangential" valueReference="1129" description="tangential penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="10000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="1130" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="210000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="1131" description="Poisson&apos;s ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_k" valueReference="1132" description="sigma_y = k (eps0 + eps_p)^n: k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="536000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_eps0" valueReference="1133" description="sigma_y = k (eps0 + eps_p)^n: eps0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0033"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_n" valueReference="1134" description="sigma_y = k (eps0 + eps_p)^n: n" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.21"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="1135" description="out-of-plane width that turns forces per unit thickness into newtons" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_refinement" valueReference="1136" description="element subdivision factor of the meshes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_increment" valueReference="1137" description="largest internal increment of the load parameter (time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_travel_increment" valueReference="1138" description="largest change of a displacement input per internal increment, 0 for none: a step that drives further is cut into equal increments within it, so coarser communication steps give the answers of steps of this size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="max_increments_per_step" valueReference="1139" description="a step needing more internal increments returns fmi2Discard (bounded work per doStep)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="newton_tolerance" valueReference="1140" description="relative residual tolerance of Newton&apos;s method" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_discretization" valueReference="1141" description="0: node-to-segment (the report&apos;s method), 1: segment-to-segment mortar" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="1142" description="stroke number: raising it starts a new workpiece in its initial state on the worn tools (their wear and alpha carried over); the other inputs then start again from zero" causality="input" variability="discrete">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_per_simulated_stroke" valueReference="1143" description="strokes each simulated stroke stands for: its wear is multiplied by this (alpha, and so mu, is not)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="update_tool_geometry" valueReference="1144" description="between strokes the rigid tools&apos; surfaces move inward by their wear depth along their normals, so that the pressure and the wear redistribute" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_done" valueReference="1145" description="strokes finished on the tools: simulated strokes finished (by raising stroke) times strokes_per_simulated_stroke" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="max_thinning" valueReference="1146" description="largest thinning of the workpiece, 1 - current/initial length of its through-thickness material lines; past 1 - exp(-hardening_n) (plane-strain necking) a step logs a warning" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="max_plastic_strain" valueReference="1147" description="largest equivalent plastic strain in the workpiece" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[1]" valueReference="1148" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[2]" valueReference="1149" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[3]" valueReference="1150" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[4]" valueReference="1151" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[5]" valueReference="1152" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[6]" valueReference="1153" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[7]" valueReference="1154" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[8]" valueReference="1155" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[9]" valueReference="1156" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[10]" valueReference="1157" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[11]" valueReference="1158" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[12]" valueReference="1159" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[13]" valueReference="1160" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[14]" valueReference="1161" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[15]" valueReference="1162" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[16]" valueReference="1163" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[17]" valueReference="1164" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[18]" valueReference="1165" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[19]" valueReference="1166" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[20]" valueReference="1167" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[21]" valueReference="1168" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[22]" valueReference="1169" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[23]" valueReference="1170" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[24]" valueReference="1171" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[25]" valueReference="1172" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[26]" valueReference="1173" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[27]" valueReference="1174" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[28]" valueReference="1175" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[29]" valueReference="1176" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[30]" valueReference="1177" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[31]" valueReference="1178" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[32]" valueReference="1179" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[33]" valueReference="1180" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[34]" valueReference="1181" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[35]" valueReference="1182" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[36]" valueReference="1183" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[37]" valueReference="1184" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[38]" valueReference="1185" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[39]" valueReference="1186" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[40]" valueReference="1187" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[41]" valueReference="1188" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[42]" valueReference="1189" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[43]" valueReference="1190" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[44]" valueReference="1191" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[45]" valueReference="1192" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[46]" valueReference="1193" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[47]" valueReference="1194" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[48]" valueReference="1195" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[49]" valueReference="1196" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[50]" valueReference="1197" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[51]" valueReference="1198" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[52]" valueReference="1199" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[53]" valueReference="1200" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[54]" valueReference="1201" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[55]" valueReference="1202" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[56]" valueReference="1203" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[57]" valueReference="1204" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[58]" valueReference="1205" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[59]" valueReference="1206" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[60]" valueReference="1207" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[61]" valueReference="1208" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[62]" valueReference="1209" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[63]" valueReference="1210" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[64]" valueReference="1211" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[65]" valueReference="1212" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[66]" valueReference="1213" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[67]" valueReference="1214" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[68]" valueReference="1215" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[69]" valueReference="1216" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[70]" valueReference="1217" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[71]" valueReference="1218" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[72]" valueReference="1219" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[73]" valueReference="1220" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[74]" valueReference="1221" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[75]" valueReference="1222" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[76]" valueReference="1223" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[77]" valueReference="1224" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[78]" valueReference="1225" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[79]" valueReference="1226" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[80]" valueReference="1227" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[81]" valueReference="1228" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[82]" valueReference="1229" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[83]" valueReference="1230" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[84]" valueReference="1231" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[85]" valueReference="1232" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[86]" valueReference="1233" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[87]" valueReference="1234" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[88]" valueReference="1235" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[89]" valueReference="1236" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[90]" valueReference="1237" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[91]" valueReference="1238" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[92]" valueReference="1239" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[93]" valueReference="1240" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[94]" valueReference="1241" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[95]" valueReference="1242" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[96]" valueReference="1243" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[97]" valueReference="1244" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[98]" valueReference="1245" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[99]" valueReference="1246" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[100]" valueReference="1247" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[101]" valueReference="1248" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[102]" valueReference="1249" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[103]" valueReference="1250" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[104]" valueReference="1251" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[105]" valueReference="1252" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[106]" valueReference="1253" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[107]" valueReference="1254" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[108]" valueReference="1255" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[109]" valueReference="1256" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[110]" valueReference="1257" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[111]" valueReference="1258" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[112]" valueReference="1259" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[113]" valueReference="1260" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[114]" valueReference="1261" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[115]" valueReference="1262" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[116]" valueReference="1263" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[117]" valueReference="1264" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[118]" valueReference="1265" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[119]" valueReference="1266" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[120]" valueReference="1267" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[121]" valueReference="1268" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[122]" valueReference="1269" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[123]" valueReference="1270" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[124]" valueReference="1271" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[125]" valueReference="1272" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[126]" valueReference="1273" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[127]" valueReference="1274" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[128]" valueReference="1275" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[129]" valueReference="1276" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[130]" valueReference="1277" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[131]" valueReference="1278" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[132]" valueReference="1279" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[133]" valueReference="1280" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[134]" valueReference="1281" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[135]" valueReference="1282" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[136]" valueReference="1283" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[137]" valueReference="1284" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[138]" valueReference="1285" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[139]" valueReference="1286" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[140]" valueReference="1287" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[141]" valueReference="1288" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[142]" valueReference="1289" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[143]" valueReference="1290" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[144]" valueReference="1291" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[145]" valueReference="1292" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[146]" valueReference="1293" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[147]" valueReference="1294" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[148]" valueReference="1295" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[149]" valueReference="1296" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[150]" valueReference="1297" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[151]" valueReference="1298" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[152]" valueReference="1299" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[153]" valueReference="1300" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[154]" valueReference="1301" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[155]" valueReference="1302" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[156]" valueReference="1303" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[157]" valueReference="1304" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[158]" valueReference="1305" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[159]" valueReference="1306" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[160]" valueReference="1307" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[161]" valueReference="1308" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[162]" valueReference="1309" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[163]" valueReference="1310" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[164]" valueReference="1311" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[165]" valueReference="1312" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[166]" valueReference="1313" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[167]" valueReference="1314" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[168]" valueReference="1315" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[169]" valueReference="1316" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[170]" valueReference="1317" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[171]" valueReference="1318" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[172]" valueReference="1319" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[173]" valueReference="1320" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[174]" valueReference="1321" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[175]" valueReference="1322" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[176]" valueReference="1323" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[177]" valueReference="1324" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[178]" valueReference="1325" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[179]" valueReference="1326" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[180]" valueReference="1327" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[181]" valueReference="1328" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[182]" valueReference="1329" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[183]" valueReference="1330" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[184]" valueReference="1331" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[185]" valueReference="1332" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[186]" valueReference="1333" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[187]" valueReference="1334" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[188]" valueReference="1335" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[189]" valueReference="1336" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[190]" valueReference="1337" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[191]" valueReference="1338" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[192]" valueReference="1339" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[193]" valueReference="1340" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[194]" valueReference="1341" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[195]" valueReference="1342" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[196]" valueReference="1343" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[197]" valueReference="1344" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[198]" valueReference="1345" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[199]" valueReference="1346" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[200]" valueReference="1347" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[201]" valueReference="1348" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[202]" valueReference="1349" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[203]" valueReference="1350" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[204]" valueReference="1351" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[205]" valueReference="1352" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[206]" valueReference="1353" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[207]" valueReference="1354" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[208]" valueReference="1355" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[209]" valueReference="1356" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[210]" valueReference="1357" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[211]" valueReference="1358" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[212]" valueReference="1359" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[213]" valueReference="1360" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[214]" valueReference="1361" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[215]" valueReference="1362" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[216]" valueReference="1363" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[217]" valueReference="1364" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[218]" valueReference="1365" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[219]" valueReference="1366" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[220]" valueReference="1367" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[221]" valueReference="1368" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[222]" valueReference="1369" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[223]" valueReference="1370" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[224]" valueReference="1371" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[225]" valueReference="1372" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[226]" valueReference="1373" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[227]" valueReference="1374" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[228]" valueReference="1375" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[229]" valueReference="1376" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[230]" valueReference="1377" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[231]" valueReference="1378" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[232]" valueReference="1379" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[233]" valueReference="1380" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[234]" valueReference="1381" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[235]" valueReference="1382" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[236]" valueReference="1383" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[237]" valueReference="1384" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[238]" valueReference="1385" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[239]" valueReference="1386" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[240]" valueReference="1387" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[241]" valueReference="1388" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[242]" valueReference="1389" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[243]" valueReference="1390" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[244]" valueReference="1391" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[245]" valueReference="1392" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[246]" valueReference="1393" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[247]" valueReference="1394" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[248]" valueReference="1395" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[249]" valueReference="1396" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[250]" valueReference="1397" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[251]" valueReference="1398" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[252]" valueReference="1399" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[253]" valueReference="1400" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[254]" valueReference="1401" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[255]" valueReference="1402" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[256]" valueReference="1403" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[257]" valueReference="1404" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[258]" valueReference="1405" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[259]" valueReference="1406" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[260]" valueReference="1407" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[261]" valueReference="1408" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[262]" valueReference="1409" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[263]" valueReference="1410" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[264]" valueReference="1411" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[265]" valueReference="1412" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[266]" valueReference="1413" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[267]" valueReference="1414" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[268]" valueReference="1415" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[269]" valueReference="1416" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[270]" valueReference="1417" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[271]" valueReference="1418" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[272]" valueReference="1419" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[273]" valueReference="1420" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[274]" valueReference="1421" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[275]" valueReference="1422" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[276]" valueReference="1423" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[277]" valueReference="1424" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[278]" valueReference="1425" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[279]" valueReference="1426" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[280]" valueReference="1427" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[281]" valueReference="1428" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[282]" valueReference="1429" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[283]" valueReference="1430" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[284]" valueReference="1431" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[285]" valueReference="1432" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[286]" valueReference="1433" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[287]" valueReference="1434" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[288]" valueReference="1435" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[289]" valueReference="1436" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[290]" valueReference="1437" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[291]" valueReference="1438" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[292]" valueReference="1439" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[293]" valueReference="1440" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[294]" valueReference="1441" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[295]" valueReference="1442" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[296]" valueReference="1443" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[297]" valueReference="1444" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[298]" valueReference="1445" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[299]" valueReference="1446" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[300]" valueReference="1447" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[301]" valueReference="1448" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[302]" valueReference="1449" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[303]" valueReference="1450" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[304]" valueReference="1451" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[305]" valueReference="1452" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[306]" valueReference="1453" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[307]" valueReference="1454" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[308]" valueReference="1455" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[309]" valueReference="1456" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[310]" valueReference="1457" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[311]" valueReference="1458" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[312]" valueReference="1459" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[313]" valueReference="1460" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[314]" valueReference="1461" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[315]" valueReference="1462" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[316]" valueReference="1463" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[317]" valueReference="1464" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[318]" valueReference="1465" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[319]" valueReference="1466" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[320]" valueReference="1467" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[321]" valueReference="1468" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[322]" valueReference="1469" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[323]" valueReference="1470" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="threads" valueReference="1471" description="threads of each step&apos;s element and contact kernels, 0 for all the cores the process may use; the answers are the same bit for bit for any number: set 1 where a study runs one FMU per core" causality="parameter" variability="fixed" initial="exact">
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
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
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
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
      <Unknown index="1286"/>
      <Unknown index="1287"/>
      <Unknown index="1288"/>
      <Unknown index="1289"/>
      <Unknown index="1290"/>
      <Unknown index="1291"/>
      <Unknown index="1292"/>
      <Unknown index="1293"/>
      <Unknown index="1294"/>
      <Unknown index="1295"/>
      <Unknown index="1296"/>
      <Unknown index="1297"/>
      <Unknown index="1298"/>
      <Unknown index="1299"/>
      <Unknown index="1300"/>
      <Unknown index="1301"/>
      <Unknown index="1302"/>
      <Unknown index="1303"/>
      <Unknown index="1304"/>
      <Unknown index="1305"/>
      <Unknown index="1306"/>
      <Unknown index="1307"/>
      <Unknown index="1308"/>
      <Unknown index="1309"/>
      <Unknown index="1310"/>
      <Unknown index="1311"/>
      <Unknown index="1312"/>
      <Unknown index="1313"/>
      <Unknown index="1314"/>
      <Unknown index="1315"/>
      <Unknown index="1316"/>
      <Unknown index="1317"/>
      <Unknown index="1318"/>
      <Unknown index="1319"/>
      <Unknown index="1320"/>
      <Unknown index="1321"/>
      <Unknown index="1322"/>
      <Unknown index="1323"/>
      <Unknown index="1324"/>
      <Unknown index="1325"/>
      <Unknown index="1326"/>
      <Unknown index="1327"/>
      <Unknown index="1328"/>
      <Unknown index="1329"/>
      <Unknown index="1330"/>
      <Unknown index="1331"/>
      <Unknown index="1332"/>
      <Unknown index="1333"/>
      <Unknown index="1334"/>
      <Unknown index="1335"/>
      <Unknown index="1336"/>
      <Unknown index="1337"/>
      <Unknown index="1338"/>
      <Unknown index="1339"/>
      <Unknown index="1340"/>
      <Unknown index="1341"/>
      <Unknown index="1342"/>
      <Unknown index="1343"/>
      <Unknown index="1344"/>
      <Unknown index="1345"/>
      <Unknown index="1346"/>
      <Unknown index="1347"/>
      <Unknown index="1348"/>
      <Unknown index="1349"/>
      <Unknown index="1350"/>
      <Unknown index="1351"/>
      <Unknown index="1352"/>
      <Unknown index="1353"/>
      <Unknown index="1354"/>
      <Unknown index="1355"/>
      <Unknown index="1356"/>
      <Unknown index="1357"/>
      <Unknown index="1358"/>
      <Unknown index="1359"/>
      <Unknown index="1360"/>
      <Unknown index="1361"/>
      <Unknown index="1362"/>
      <Unknown index="1363"/>
      <Unknown index="1364"/>
      <Unknown index="1365"/>
      <Unknown index="1366"/>
      <Unknown index="1367"/>
      <Unknown index="1368"/>
      <Unknown index="1369"/>
      <Unknown index="1370"/>
      <Unknown index="1371"/>
      <Unknown index="1372"/>
      <Unknown index="1373"/>
      <Unknown index="1374"/>
      <Unknown index="1375"/>
      <Unknown index="1376"/>
      <Unknown index="1377"/>
      <Unknown index="1378"/>
      <Unknown index="1379"/>
      <Unknown index="1380"/>
      <Unknown index="1381"/>
      <Unknown index="1382"/>
      <Unknown index="1383"/>
      <Unknown index="1384"/>
      <Unknown index="1385"/>
      <Unknown index="1386"/>
      <Unknown index="1387"/>
      <Unknown index="1388"/>
      <Unknown index="1389"/>
      <Unknown index="1390"/>
      <Unknown index="1391"/>
      <Unknown index="1392"/>
      <Unknown index="1393"/>
      <Unknown index="1394"/>
      <Unknown index="1395"/>
      <Unknown index="1396"/>
      <Unknown index="1397"/>
      <Unknown index="1398"/>
      <Unknown index="1399"/>
      <Unknown index="1400"/>
      <Unknown index="1401"/>
      <Unknown index="1402"/>
      <Unknown index="1403"/>
      <Unknown index="1404"/>
      <Unknown index="1405"/>
      <Unknown index="1406"/>
      <Unknown index="1407"/>
      <Unknown index="1408"/>
      <Unknown index="1409"/>
      <Unknown index="1410"/>
      <Unknown index="1411"/>
      <Unknown index="1412"/>
      <Unknown index="1413"/>
      <Unknown index="1414"/>
      <Unknown index="1415"/>
      <Unknown index="1416"/>
      <Unknown index="1417"/>
      <Unknown index="1418"/>
      <Unknown index="1419"/>
      <Unknown index="1420"/>
      <Unknown index="1421"/>
      <Unknown index="1422"/>
      <Unknown index="1423"/>
      <Unknown index="1424"/>
      <Unknown index="1425"/>
      <Unknown index="1426"/>
      <Unknown index="1427"/>
      <Unknown index="1428"/>
      <Unknown index="1429"/>
      <Unknown index="1430"/>
      <Unknown index="1431"/>
      <Unknown index="1432"/>
      <Unknown index="1433"/>
      <Unknown index="1434"/>
      <Unknown index="1435"/>
      <Unknown index="1436"/>
      <Unknown index="1437"/>
      <Unknown index="1438"/>
      <Unknown index="1439"/>
      <Unknown index="1440"/>
      <Unknown index="1441"/>
      <Unknown index="1442"/>
      <Unknown index="1443"/>
      <Unknown index="1444"/>
      <Unknown index="1445"/>
      <Unknown index="1446"/>
      <Unknown index="1447"/>
      <Unknown index="1448"/>
      <Unknown index="1449"/>
      <Unknown index="1450"/>
      <Unknown index="1451"/>
      <Unknown index="1452"/>
      <Unknown index="1453"/>
      <Unknown index="1454"/>
      <Unknown index="1455"/>
      <Unknown index="1456"/>
      <Unknown index="1457"/>
      <Unknown index="1458"/>
      <Unknown index="1459"/>
      <Unknown index="1460"/>
      <Unknown index="1461"/>
      <Unknown index="1462"/>
      <Unknown index="1463"/>
      <Unknown index="1464"/>
      <Unknown index="1465"/>
      <Unknown index="1466"/>
      <Unknown index="1467"/>
      <Unknown index="1468"/>
      <Unknown index="1469"/>
      <Unknown index="1470"/>
      <Unknown index="1471"/>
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
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
      <Unknown index="1286"/>
      <Unknown index="1287"/>
      <Unknown index="1288"/>
      <Unknown index="1289"/>
      <Unknown index="1290"/>
      <Unknown index="1291"/>
      <Unknown index="1292"/>
      <Unknown index="1293"/>
      <Unknown index="1294"/>
      <Unknown index="1295"/>
      <Unknown index="1296"/>
      <Unknown index="1297"/>
      <Unknown index="1298"/>
      <Unknown index="1299"/>
      <Unknown index="1300"/>
      <Unknown index="1301"/>
      <Unknown index="1302"/>
      <Unknown index="1303"/>
      <Unknown index="1304"/>
      <Unknown index="1305"/>
      <Unknown index="1306"/>
      <Unknown index="1307"/>
      <Unknown index="1308"/>
      <Unknown index="1309"/>
      <Unknown index="1310"/>
      <Unknown index="1311"/>
      <Unknown index="1312"/>
      <Unknown index="1313"/>
      <Unknown index="1314"/>
      <Unknown index="1315"/>
      <Unknown index="1316"/>
      <Unknown index="1317"/>
      <Unknown index="1318"/>
      <Unknown index="1319"/>
      <Unknown index="1320"/>
      <Unknown index="1321"/>
      <Unknown index="1322"/>
      <Unknown index="1323"/>
      <Unknown index="1324"/>
      <Unknown index="1325"/>
      <Unknown index="1326"/>
      <Unknown index="1327"/>
      <Unknown index="1328"/>
      <Unknown index="1329"/>
      <Unknown index="1330"/>
      <Unknown index="1331"/>
      <Unknown index="1332"/>
      <Unknown index="1333"/>
      <Unknown index="1334"/>
      <Unknown index="1335"/>
      <Unknown index="1336"/>
      <Unknown index="1337"/>
      <Unknown index="1338"/>
      <Unknown index="1339"/>
      <Unknown index="1340"/>
      <Unknown index="1341"/>
      <Unknown index="1342"/>
      <Unknown index="1343"/>
      <Unknown index="1344"/>
      <Unknown index="1345"/>
      <Unknown index="1346"/>
      <Unknown index="1347"/>
      <Unknown index="1348"/>
      <Unknown index="1349"/>
      <Unknown index="1350"/>
      <Unknown index="1351"/>
      <Unknown index="1352"/>
      <Unknown index="1353"/>
      <Unknown index="1354"/>
      <Unknown index="1355"/>
      <Unknown index="1356"/>
      <Unknown index="1357"/>
      <Unknown index="1358"/>
      <Unknown index="1359"/>
      <Unknown index="1360"/>
      <Unknown index="1361"/>
      <Unknown index="1362"/>
      <Unknown index="1363"/>
      <Unknown index="1364"/>
      <Unknown index="1365"/>
      <Unknown index="1366"/>
      <Unknown index="1367"/>
      <Unknown index="1368"/>
      <Unknown index="1369"/>
      <Unknown index="1370"/>
      <Unknown index="1371"/>
      <Unknown index="1372"/>
      <Unknown index="1373"/>
      <Unknown index="1374"/>
      <Unknown index="1375"/>
      <Unknown index="1376"/>
      <Unknown index="1377"/>
      <Unknown index="1378"/>
      <Unknown index="1379"/>
      <Unknown index="1380"/>
      <Unknown index="1381"/>
      <Unknown index="1382"/>
      <Unknown index="1383"/>
      <Unknown index="1384"/>
      <Unknown index="1385"/>
      <Unknown index="1386"/>
      <Unknown index="1387"/>
      <Unknown index="1388"/>
      <Unknown index="1389"/>
      <Unknown index="1390"/>
      <Unknown index="1391"/>
      <Unknown index="1392"/>
      <Unknown index="1393"/>
      <Unknown index="1394"/>
      <Unknown index="1395"/>
      <Unknown index="1396"/>
      <Unknown index="1397"/>
      <Unknown index="1398"/>
      <Unknown index="1399"/>
      <Unknown index="1400"/>
      <Unknown index="1401"/>
      <Unknown index="1402"/>
      <Unknown index="1403"/>
      <Unknown index="1404"/>
      <Unknown index="1405"/>
      <Unknown index="1406"/>
      <Unknown index="1407"/>
      <Unknown index="1408"/>
      <Unknown index="1409"/>
      <Unknown index="1410"/>
      <Unknown index="1411"/>
      <Unknown index="1412"/>
      <Unknown index="1413"/>
      <Unknown index="1414"/>
      <Unknown index="1415"/>
      <Unknown index="1416"/>
      <Unknown index="1417"/>
      <Unknown index="1418"/>
      <Unknown index="1419"/>
      <Unknown index="1420"/>
      <Unknown index="1421"/>
      <Unknown index="1422"/>
      <Unknown index="1423"/>
      <Unknown index="1424"/>
      <Unknown index="1425"/>
      <Unknown index="1426"/>
      <Unknown index="1427"/>
      <Unknown index="1428"/>
      <Unknown index="1429"/>
      <Unknown index="1430"/>
      <Unknown index="1431"/>
      <Unknown index="1432"/>
      <Unknown index="1433"/>
      <Unknown index="1434"/>
      <Unknown index="1435"/>
      <Unknown index="1436"/>
      <Unknown index="1437"/>
      <Unknown index="1438"/>
      <Unknown index="1439"/>
      <Unknown index="1440"/>
      <Unknown index="1441"/>
      <Unknown index="1442"/>
      <Unknown index="1443"/>
      <Unknown index="1444"/>
      <Unknown index="1445"/>
      <Unknown index="1446"/>
      <Unknown index="1447"/>
      <Unknown index="1448"/>
      <Unknown index="1449"/>
      <Unknown index="1450"/>
      <Unknown index="1451"/>
      <Unknown index="1452"/>
      <Unknown index="1453"/>
      <Unknown index="1454"/>
      <Unknown index="1455"/>
      <Unknown index="1456"/>
      <Unknown index="1457"/>
      <Unknown index="1458"/>
      <Unknown index="1459"/>
      <Unknown index="1460"/>
      <Unknown index="1461"/>
      <Unknown index="1462"/>
      <Unknown index="1463"/>
      <Unknown index="1464"/>
      <Unknown index="1465"/>
      <Unknown index="1466"/>
      <Unknown index="1467"/>
      <Unknown index="1468"/>
      <Unknown index="1469"/>
      <Unknown index="1470"/>
      <Unknown index="1471"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
