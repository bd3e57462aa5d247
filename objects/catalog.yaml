box:
  extents_m:
  - 0.12
  - 0.08
  - 0.05
  faces: 12
  file: box.stl
  hull_vertices: 8
bracket:
  extents_m:
  - 0.05
  - 0.03
  - 0.03
  faces: 26
  file: bracket.stl
  hull_vertices: 10
cone:
  extents_m:
  - 0.08
  - 0.08
  - 0.1
  faces: 64
  file: cone.stl
  hull_vertices: 33
cone_like:
  extents_m:
  - 0.0898
  - 0.05993
  - 0.09
  faces: 64
  file: cone_like.stl
  hull_vertices: 34
gear:
  extents_m:
  - 0.05993
  - 0.05993
  - 0.01
  faces: 1088
  file: gear.stl
  hull_vertices: 80
hex_nut:
  extents_m:
  - 0.01663
  - 0.017
  - 0.008
  faces: 1072
  file: hex_nut.stl
  hull_vertices: 24
piston:
  extents_m:
  - 0.08
  - 0.08
  - 0.07
  faces: 7014
  file: piston.stl
  hull_vertices: 861
pyramid:
  extents_m:
  - 0.12
  - 0.12
  - 0.065
  faces: 6
  file: pyramid.stl
  hull_vertices: 5
rock:
  extents_m:
  - 0.13303
  - 0.09932
  - 0.07676
  faces: 1280
  file: rock.stl
  hull_vertices: 162
scissors_closed:
  band_thickness_m: 0.006
  extents_m:
  - 0.179
  - 0.071
  - 0.008
  faces: 2010
  file: scissors_closed.stl
  hull_vertices: 192
  opening_deg: 0.0
scissors_open:
  band_thickness_m: 0.006
  extents_m:
  - 0.17098
  - 0.09469
  - 0.008
  faces: 2022
  file: scissors_open.stl
  hull_vertices: 186
  opening_deg: 12.0
spindle:
  extents_m:
  - 0.04
  - 0.03464
  - 0.14
  faces: 12
  file: spindle.stl
  hull_vertices: 8
tetrahedron:
  extents_m:
  - 0.07071
  - 0.07071
  - 0.07071
  faces: 4
  file: tetrahedron.stl
  hull_vertices: 4
