auvplan_module(terrain
  SOURCES terrain.cpp gdal_reader.cpp netcdf_classic.cpp synthetic.cpp load_terrain.cpp
  DEPS auvplan_core Eigen3::Eigen
  PRIVATE_DEPS GDAL::GDAL fmt::fmt)
target_compile_definitions(auvplan_terrain PRIVATE AUVPLAN_ETOPO5_FILE="${AUVPLAN_ETOPO5_FILE}")
