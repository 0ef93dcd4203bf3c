# Sleeveless vest (tank top), lying front-up. Frame and conventions as in tshirt_short.yaml.
# The armholes are open edges curving inwards from the shoulder to the armpit.
name: vest
category: vest
description: Sleeveless vest with a scoop neck.
keypoints:
  neck_left:      {xy: [-0.100, 0.340], range_m: {x: [-0.015, 0.012], y: [-0.010, 0.010]}}
  neck_right:     {mirror: neck_left}
  neck_front:     {xy: [0.000, 0.200], range_m: {y: [-0.040, 0.030]}}
  neck_back:      {xy: [0.000, 0.310], range_m: {y: [-0.010, 0.010]}}
  shoulder_left:  {xy: [-0.170, 0.315], range_m: {x: [-0.025, 0.015], y: [-0.010, 0.010]}}
  shoulder_right: {mirror: shoulder_left}
  armpit_left:    {xy: [-0.235, 0.080], range_m: {x: [-0.025, 0.015], y: [-0.030, 0.025]}}
  armpit_right:   {mirror: armpit_left}
  waist_left:     {xy: [-0.245, -0.360], range_m: {x: [-0.035, 0.030], y: [-0.050, 0.040]}}
  waist_right:    {mirror: waist_left}
edges:
  - {from: neck_left, to: neck_front, controls: [[0.25, -0.30], [0.75, -0.25]], mirrored: true}
  - {from: neck_left, to: neck_back, controls: [[0.04, -0.16], [0.58, -0.09]], mirrored: true}
  - {from: neck_left, to: shoulder_left, seam: true, mirrored: true}
  - {from: shoulder_left, to: armpit_left, controls: [[0.55, 0.28]], mirrored: true}   # armhole: open
  - {from: armpit_left, to: waist_left, controls: [[0.5, 0.02]], seam: true, mirrored: true}
  - {from: waist_left, to: waist_right}                                               # hem: open
layers:
  front: [neck_left, neck_front, neck_right, shoulder_right, armpit_right, waist_right, waist_left, armpit_left,
          shoulder_left]
  back:  [neck_left, neck_back, neck_right, shoulder_right, armpit_right, waist_right, waist_left, armpit_left,
          shoulder_left]
profile: {thickness_m: 0.045, width_m: 0.085}
