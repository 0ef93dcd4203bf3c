# Long trousers, lying front-up. Frame and conventions as in tshirt_short.yaml.
# Outer and inner leg seams are sewn; the waist and both leg openings are open edges.
name: trousers
category: trousers
description: Straight-leg long trousers.
keypoints:
  waist_left:      {xy: [-0.250, 0.500], range_m: {x: [-0.030, 0.030], y: [-0.010, 0.010]}}
  waist_right:     {mirror: waist_left}
  waist_front:     {xy: [0.000, 0.490], range_m: {y: [-0.010, 0.010]}}
  crotch:          {xy: [0.000, 0.200], range_m: {y: [-0.050, 0.050]}}
  leg_left_outer:  {xy: [-0.285, -0.450], range_m: {x: [-0.030, 0.030], y: [-0.100, 0.100]}}
  leg_right_outer: {mirror: leg_left_outer}
  leg_left_inner:  {xy: [-0.080, -0.450], range_m: {x: [-0.030, 0.030], y: [-0.100, 0.100]}}
  leg_right_inner: {mirror: leg_left_inner}
edges:
  - {from: waist_left, to: waist_front, controls: [[0.5, -0.01]], mirrored: true}   # waist: open
  - {from: waist_left, to: leg_left_outer, controls: [[0.3, 0.015]], seam: true, mirrored: true}
  - {from: leg_left_outer, to: leg_left_inner, mirrored: true}                     # leg opening: open
  - {from: leg_left_inner, to: crotch, controls: [[0.80, 0.06]], seam: true, mirrored: true}
layers:
  front: [waist_left, waist_front, waist_right, leg_right_outer, leg_right_inner, crotch, leg_left_inner,
          leg_left_outer]
  back:  [waist_left, waist_front, waist_right, leg_right_outer, leg_right_inner, crotch, leg_left_inner,
          leg_left_outer]
parts:
  leg_left:  [waist_left, waist_front, crotch, leg_left_inner, leg_left_outer]
  leg_right: [waist_right, waist_front, crotch, leg_right_inner, leg_right_outer]
profile: {thickness_m: 0.04, width_m: 0.08}
