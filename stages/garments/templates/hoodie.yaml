# Hoodie with long sleeves, lying front-up with the hood laid flat above the shoulders.
# The hood is a single flap of the back layer, above the front's neck opening; its border is open.
# Frame and conventions as in tshirt_short.yaml.
name: hoodie
category: hoodie
description: Pullover hoodie with long sleeves and a hood.
keypoints:
  neck_left:          {xy: [-0.100, 0.345], range_m: {x: [-0.012, 0.012], y: [-0.010, 0.010]}}
  neck_right:         {mirror: neck_left}
  neck_front:         {xy: [0.000, 0.250], range_m: {y: [-0.030, 0.015]}}
  hood_top:           {xy: [0.000, 0.700], range_m: {y: [-0.040, 0.040]}}
  shoulder_left:      {xy: [-0.250, 0.300], range_m: {x: [-0.030, 0.025], y: [-0.015, 0.010]}}
  shoulder_right:     {mirror: shoulder_left}
  sleeve_left_top:    {xy: [-0.598, -0.086], range_m: {x: [-0.040, 0.030], y: [-0.050, 0.040]}}
  sleeve_right_top:   {mirror: sleeve_left_top}
  sleeve_left_bottom: {xy: [-0.509, -0.166], range_m: {x: [-0.020, 0.020], y: [-0.030, 0.030]}}
  sleeve_right_bottom: {mirror: sleeve_left_bottom}
  armpit_left:        {xy: [-0.260, 0.090], range_m: {x: [-0.020, 0.015], y: [-0.020, 0.015]}}
  armpit_right:       {mirror: armpit_left}
  waist_left:         {xy: [-0.260, -0.380], range_m: {x: [-0.040, 0.030], y: [-0.050, 0.040]}}
  waist_right:        {mirror: waist_left}
edges:
  - {from: neck_left, to: neck_front, controls: [[0.33, -0.37], [0.72, -0.25]], mirrored: true}
  - {from: neck_left, to: hood_top, controls: [[0.20, 0.45], [0.80, 0.35]], mirrored: true}   # hood border: open
  - {from: neck_left, to: shoulder_left, seam: true, mirrored: true}
  - {from: shoulder_left, to: sleeve_left_top, seam: true, mirrored: true}
  - {from: sleeve_left_top, to: sleeve_left_bottom, mirrored: true}          # cuff: open
  - {from: sleeve_left_bottom, to: armpit_left, seam: true, mirrored: true}
  - {from: armpit_left, to: waist_left, controls: [[0.5, 0.015]], seam: true, mirrored: true}
  - {from: waist_left, to: waist_right}                                     # hem: open
layers:
  front: [neck_left, neck_front, neck_right, shoulder_right, sleeve_right_top, sleeve_right_bottom, armpit_right,
          waist_right, waist_left, armpit_left, sleeve_left_bottom, sleeve_left_top, shoulder_left]
  back:  [neck_left, hood_top, neck_right, shoulder_right, sleeve_right_top, sleeve_right_bottom, armpit_right,
          waist_right, waist_left, armpit_left, sleeve_left_bottom, sleeve_left_top, shoulder_left]
parts:
  sleeve_left:  [shoulder_left, sleeve_left_top, sleeve_left_bottom, armpit_left]
  sleeve_right: [shoulder_right, sleeve_right_top, sleeve_right_bottom, armpit_right]
  hood:         [neck_left, hood_top, neck_right]
profile: {thickness_m: 0.07, width_m: 0.10}
