# A synthetic MPEM calibration with what the four real files lack: multipole orders 2 and 3 in B terms and
# A terms (regular harmonics r^n P_n) of orders 1..3, one source of each kind per coil, plus an offset entry.
System_Name: multipole orders (synthetic)
Workspace_Dimensions:
  - [-0.01, 0.01]
  - [-0.01, 0.01]
  - [-0.005, 0.005]
Coil_List:
  - Coil_0
  - Coil_1
  - Coil_2
  - Offset
Coil_0:
  Source_List: [Src_0, Src_1]
  Src_0:
    Source_Position: [0.06, 0.01, -0.02]
    Source_Direction: [-1, 0.2, 0.3]
    A_Coeff: ~
    B_Coeff: [1.2e-7, 3.0e-9, -8.0e-11]
  Src_1:
    Source_Position: [-0.03, 0.04, 0.03]
    Source_Direction: [0.1, 0.2, 1]
    A_Coeff: [4.0e-4, 1.5e-2, 0.3]
    B_Coeff: ~
Coil_1:
  Source_List: [Src_0, Src_1]
  Src_0:
    Source_Position: [-0.01, 0.07, 0.01]
    Source_Direction: [0.1, -1, 0]
    A_Coeff: ~
    B_Coeff: [1.0e-7, -4.0e-9, 6.0e-11]
  Src_1:
    Source_Position: [0.05, -0.02, -0.04]
    Source_Direction: [1, 1, 0]
    A_Coeff: [-3.0e-4, 2.0e-2, -0.2]
    B_Coeff: ~
Coil_2:
  Source_List: [Src_0]
  Src_0:
    Source_Position: [0.01, -0.01, -0.06]
    Source_Direction: [0, 0.1, 1]
    A_Coeff: ~
    B_Coeff: [1.5e-7, 2.0e-9, 5.0e-11]
Offset:
  Source_List: [Src_0]
  Src_0:
    Source_Position: [0.2, 0.2, 0.1]
    Source_Direction: [-1, -1, 0]
    A_Coeff: ~
    B_Coeff: [2.0e-5]
