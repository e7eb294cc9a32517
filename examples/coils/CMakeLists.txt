# Coil-system examples: mappings of the four MPEM-calibrated systems (needs ../shared/calibration/mpem) and the
# MFG-100 capacity report from its measured maps (needs the MFG-100 calibration).
set(mpem_dir ${MAGMPC_SHARED_DIR}/calibration/mpem)
if(EXISTS ${mpem_dir}/OctoMag_Calibration.yaml)
  foreach(name octomag minimag cardiomag navion)
    magmpc_spec_data_files(${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml ${mpem_dir} files)
    magmpc_add_solver(${name} SPEC ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml DATA_DIR ${mpem_dir} DEPENDS ${files})
  endforeach()
else()
  message(STATUS "MPEM calibrations not found in ${mpem_dir}: their example mappings are not built")
endif()

set(mfg100_dir ${MAGMPC_SHARED_DIR}/calibration/mfg-100)
if(NOT EXISTS ${mfg100_dir}/coil0.txt)
  message(STATUS "MFG-100 calibration not found in ${mfg100_dir}: the capacity report is not built")
  return()
endif()
magmpc_spec_data_files(${CMAKE_CURRENT_SOURCE_DIR}/mfg100_capacity.yaml ${mfg100_dir} mfg100_files)
magmpc_add_solver(mfg100_capacity SPEC ${CMAKE_CURRENT_SOURCE_DIR}/mfg100_capacity.yaml DATA_DIR ${mfg100_dir}
  DEPENDS ${mfg100_files})
add_executable(mfg100_capacity_report mfg100_capacity.cpp)
target_link_libraries(mfg100_capacity_report PRIVATE mfg100_capacity magmpc_sanitizers)
magmpc_strict_cxx(mfg100_capacity_report)
