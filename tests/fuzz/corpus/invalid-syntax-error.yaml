# an unclosed flow mapping
region: {lon_min_deg: 111, lon_max_deg: 113
bathymetry: {source: etopo5}
