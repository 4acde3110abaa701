<mujoco model="dcmstress">
<compiler angle="radian" inertiafromgeom="false" boundmass="0" boundinertia="0"/>
<option timestep="0.001" gravity="0 0 -9.81" integrator="Euler" solver="Newton" cone="elliptic" impratio="10"/>
<size nconmax="100" njmax="500"/>
<default><geom solref="0.01 1"/></default>
<worldbody>
<geom name="ground" type="plane" size="0 0 1" contype="1" conaffinity="0" condim="3" friction="0.9 0 0"/>
<body name="s0" pos="0 0 0" quat="1 0 0 0">
<freejoint/>
<inertial pos="0.010867624102326329 -0.0027040290635160454 0.075" quat="0.6452015310981098 -0.20113330143557612 0.7023642241401725 0.22348350268029687" mass="12" diaginertia="0.08247233870650164 0.2294703143577288 0.2617802574306637"/>
<geom name="s0_g0" type="box" size="0.1 0.15 0.1" pos="0 0 0" quat="1 0 0 0" contype="0" conaffinity="1" condim="3" priority="1" friction="0.45 0 0"/>
<geom name="s0_g1" type="sphere" size="0.1" pos="0.02 0 0.3" quat="0.9689124217106448 0 0 0.24740395925452296" contype="0" conaffinity="1" condim="3" priority="1" friction="0.45 0 0"/>
<body name="s1" pos="0 0.1 -0.1" quat="1 0 0 0">
<joint type="hinge" pos="0 0 0" axis="0 1 0" limited="true" range="-1.5 1.5" solreflimit="0.002 1"/>
<inertial pos="0.005 0 -0.20000000000000004" quat="0.6532814824381883 -0.27059805007309873 0.6532814824381882 0.2705980500730988" mass="3" diaginertia="0.005 0.038999999999999965 0.04099999999999997"/>
<geom name="s1_g0" type="cylinder" size="0.05 0.15" pos="0 0 -0.2" quat="1 0 0 0" contype="0" conaffinity="1" condim="3" priority="1" friction="0.45 0 0"/>
<body name="s2" pos="0 0 -0.4" quat="1 0 0 0">
<joint type="hinge" pos="0 0 0" axis="0 1 0" limited="true" range="0 2" solreflimit="0.002 1"/>
<inertial pos="0 0 -0.2" quat="1 0 0 0" mass="2.5" diaginertia="0.03499999999999999 0.03499999999999999 0.004"/>
<geom name="s2_g0" type="cylinder" size="0.04 0.15" pos="0 0 -0.2" quat="1 0 0 0" contype="0" conaffinity="1" condim="3" priority="1" friction="0.45 0 0"/>
<body name="s3" pos="0 0 -0.4" quat="1 0 0 0">
<joint type="hinge" pos="0 0 0" axis="0 1 0" limited="true" range="-0.8 0.8" solreflimit="0.002 1"/>
<inertial pos="0.03 0 -0.05" quat="1 0 0 0" mass="1" diaginertia="0.002 0.004 0.004"/>
<geom name="s3_g0" type="box" size="0.095 0.0475 0.025" pos="0.04 0 -0.055" quat="1 0 0 0" contype="0" conaffinity="1" condim="3" priority="1" friction="0.81 0 0"/>
</body>
</body>
</body>
<body name="s4" pos="0 -0.1 -0.1" quat="1 0 0 0">
<joint type="hinge" pos="0 0 0" axis="0 1 0" limited="true" range="-1.5 1.5" solreflimit="0.002 1"/>
<inertial pos="0.005 0 -0.20000000000000004" quat="0.27059805007309873 0.6532814824381883 -0.2705980500730988 0.6532814824381882" mass="3" diaginertia="0.005 0.038999999999999965 0.04099999999999997"/>
<geom name="s4_g0" type="cylinder" size="0.05 0.15" pos="0 0 -0.2" quat="1 0 0 0" contype="0" conaffinity="1" condim="3" priority="1" friction="0.45 0 0"/>
<body name="s5" pos="0 0 -0.4" quat="1 0 0 0">
<joint type="hinge" pos="0 0 0" axis="0 1 0" limited="true" range="0 2" solreflimit="0.002 1"/>
<inertial pos="0 0 -0.2" quat="1 0 0 0" mass="2.5" diaginertia="0.03499999999999999 0.03499999999999999 0.004"/>
<geom name="s5_g0" type="cylinder" size="0.04 0.15" pos="0 0 -0.2" quat="1 0 0 0" contype="0" conaffinity="1" condim="3" priority="1" friction="0.45 0 0"/>
<body name="s6" pos="0 0 -0.4" quat="1 0 0 0">
<joint type="hinge" pos="0 0 0" axis="0 1 0" limited="true" range="-0.8 0.8" solreflimit="0.002 1"/>
<inertial pos="0.03 0 -0.05" quat="1 0 0 0" mass="1" diaginertia="0.002 0.004 0.004"/>
<geom name="s6_g0" type="box" size="0.095 0.0475 0.025" pos="0.04 0 -0.055" quat="1 0 0 0" contype="0" conaffinity="1" condim="3" priority="1" friction="0.81 0 0"/>
</body>
</body>
</body>
</body>
</worldbody>
<contact>
<pair geom1="s3_g0" geom2="s6_g0" condim="3" friction="0.81 0.81 0 0 0"/>
</contact>
</mujoco>
