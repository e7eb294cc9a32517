System_Name: bad
Workspace_Dimensions:
  - [-0.01, 0.01]
  - [-0.01, 0.01]
  - [-0.01, 0.01]
Coil_List:
  - Coil_0
  - Coil_1
  - Coil_2
Coil_0:
  Source_List: [Src_0]
  Src_0:
    Source_Position: [0.05, 0, 0]
    Source_Direction: [-1, 0, 0]
    A_Coeff: ~
    B_Coeff: [1e-7]
Coil_1:
  Source_List: [Src_0]
  Src_0:
    Source_Position: [0, 0.05, 0]
    Source_Direction: [0, -1, 0]
    A_Coeff: ~
    B_Coeff: [1e-7]
Coil_9:
  Source_List: [Src_0]
  Src_0:
    Source_Position: [0, 0, -0.05]
    Source_Direction: [0, 0, 1]
    A_Coeff: ~
    B_Coeff: [1e-7]
