<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wearsim sliding block" guid="{6931c912-48ff-85fb-06a6-6165c7a6501e}" description="Report 3.1: a deformable block pressed on a rigid plane and pulled along it, with mu(alpha) friction and Archard wear" generationTool="wearsim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SlidingBlock" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/Pa">
      <BaseUnit kg="-1" m="1" s="2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="tool_displacement" valueReference="0" description="horizontal displacement of the block&apos;s pulled top edge" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_force" valueReference="1" description="vertical load pressing the block on the surface" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulling_reaction" valueReference="2" description="horizontal reaction at the pulled nodes" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mu_avg" valueReference="3" description="sum |t_T| / sum t_N over the slave nodes in contact" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[1]" valueReference="4" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[2]" valueReference="5" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[3]" valueReference="6" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[4]" valueReference="7" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[5]" valueReference="8" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[6]" valueReference="9" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[7]" valueReference="10" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[8]" valueReference="11" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[9]" valueReference="12" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[10]" valueReference="13" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[11]" valueReference="14" description="Archard wear depth (K/H) sum t_N gamma at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[1]" valueReference="15" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[2]" valueReference="16" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[3]" valueReference="17" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[4]" valueReference="18" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[5]" valueReference="19" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[6]" valueReference="20" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[7]" valueReference="21" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[8]" valueReference="22" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[9]" valueReference="23" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[10]" valueReference="24" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[11]" valueReference="25" description="the report&apos;s unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[1]" valueReference="26" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[2]" valueReference="27" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[3]" valueReference="28" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[4]" valueReference="29" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[5]" valueReference="30" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[6]" valueReference="31" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[7]" valueReference="32" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[8]" valueReference="33" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[9]" valueReference="34" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[10]" valueReference="35" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009000000000000001"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_x[11]" valueReference="36" description="station position along the block bottom from its left end (reference)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="normal_force" valueReference="37" description="sum of the normal contact forces on the surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="max_wear_depth" valueReference="38" description="largest wear depth over the slave nodes" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="frictional_work" valueReference="39" description="frictional work dissipated on the slave surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="max_penetration" valueReference="40" description="largest penetration of a slave node" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="newton_iterations" valueReference="41" description="Newton iterations of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="increments" valueReference="42" description="internal increments of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="converged" valueReference="43" description="the last step converged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="mu0" valueReference="44" description="friction coefficient of the virgin surface" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a1" valueReference="45" description="mu(alpha) coefficient of alpha^1: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="-6.66e-10"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a2" valueReference="46" description="mu(alpha) coefficient of alpha^2: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a3" valueReference="47" description="mu(alpha) coefficient of alpha^3: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a4" valueReference="48" description="mu(alpha) coefficient of alpha^4: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a5" valueReference="49" description="mu(alpha) coefficient of alpha^5: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="50" description="0: alpha = accumulated slip, 1: alpha = frictional work density" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="K_over_H" valueReference="51" description="Archard wear coefficient over hardness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" start="1.56e-14"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_normal" valueReference="52" description="normal penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="1e20"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_tangential" valueReference="53" description="tangential penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="1e20"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="54" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="210000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="55" description="Poisson&apos;s ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_k" valueReference="56" description="sigma_y = k (eps0 + eps_p)^n: k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="536000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_eps0" valueReference="57" description="sigma_y = k (eps0 + eps_p)^n: eps0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0033"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_n" valueReference="58" description="sigma_y = k (eps0 + eps_p)^n: n" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.21"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="59" description="out-of-plane width that turns forces per unit thickness into newtons" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_refinement" valueReference="60" description="element subdivision factor of the meshes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_increment" valueReference="61" description="largest internal increment of the load parameter (time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_travel_increment" valueReference="62" description="largest change of a displacement input per internal increment, 0 for none: a step that drives further is cut into equal increments within it, so coarser communication steps give the answers of steps of this size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_increments_per_step" valueReference="63" description="a step needing more internal increments returns fmi2Discard (bounded work per doStep)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="newton_tolerance" valueReference="64" description="relative residual tolerance of Newton&apos;s method" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-8"/>
    </ScalarVariable>
    <ScalarVariable name="contact_discretization" valueReference="65" description="0: node-to-segment (the report&apos;s method), 1: segment-to-segment mortar" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="threads" valueReference="66" description="threads of each step&apos;s element and contact kernels, 0 for all the cores the process may use; the answers are the same bit for bit for any number: set 1 where a study runs one FMU per core" causality="parameter" variability="fixed" initial="exact">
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
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
