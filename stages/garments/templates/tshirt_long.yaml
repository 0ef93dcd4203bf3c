# Long-sleeved t-shirt, lying front-up, sleeves hanging at about 48 degrees below horizontal.
# Frame and conventions as in tshirt_short.yaml.
name: tshirt_long
category: tshirt
description: Crew-neck t-shirt with long sleeves.
keypoints:
  neck_left:          {xy: [-0.090, 0.340], range_m: {x: [-0.012, 0.012], y: [-0.010, 0.010]}}
  neck_right:         {mirror: neck_left}
  neck_front:         {xy: [0.000, 0.260], range_m: {y: [-0.030, 0.015]}}
  neck_back:          {xy: [0.000, 0.320], range_m: {y: [-0.008, 0.008]}}
  shoulder_left:      {xy: [-0.230, 0.300], range_m: {x: [-0.030, 0.025], y: [-0.015, 0.010]}}
  shoulder_right:     {mirror: shoulder_left}
  sleeve_left_top:    {xy: [-0.578, -0.086], range_m: {x: [-0.040, 0.030], y: [-0.050, 0.040]}}
  sleeve_right_top:   {mirror: sleeve_left_top}
  sleeve_left_bottom: {xy: [-0.489, -0.166], range_m: {x: [-0.020, 0.020], y: [-0.030, 0.030]}}
  sleeve_right_bottom: {mirror: sleeve_left_bottom}
  armpit_left:        {xy: [-0.240, 0.105], range_m: {x: [-0.020, 0.015], y: [-0.020, 0.015]}}
  armpit_right:       {mirror: armpit_left}
  waist_left:         {xy: [-0.250, -0.360], range_m: {x: [-0.040, 0.030], y: [-0.050, 0.040]}}
  waist_right:        {mirror: waist_left}
edges:
  - {from: neck_left, to: neck_front, controls: [[0.33, -0.37], [0.72, -0.25]], mirrored: true}
  - {from: neck_left, to: neck_back, controls: [[0.04, -0.16], [0.58, -0.09]], mirrored: true}
  - {from: neck_left, to: shoulder_left, seam: true, mirrored: true}
  - {from: shoulder_left, to: sleeve_left_top, seam: true, mirrored: true}
  - {from: sleeve_left_top, to: sleeve_left_bottom, mirrored: true}          # cuff: open
  - {from: sleeve_left_bottom, to: armpit_left, seam: true, mirrored: true}
  - {from: armpit_left, to: waist_left, controls: [[0.5, 0.02]], seam: true, mirrored: true}
  - {from: waist_left, to: waist_right}                                     # hem: open
layers:
  front: [neck_left, neck_front, neck_right, shoulder_right, sleeve_right_top, sleeve_right_bottom, armpit_right,
          waist_right, waist_left, armpit_left, sleeve_left_bottom, sleeve_left_top, shoulder_left]
  back:  [neck_left, neck_back, neck_right, shoulder_right, sleeve_right_top, sleeve_right_bottom, armpit_right,
          waist_right, waist_left, armpit_left, sleeve_left_bottom, sleeve_left_top, shoulder_left]
parts:
  sleeve_left:  [shoulder_left, sleeve_left_top, sleeve_left_bottom, armpit_left]
  sleeve_right: [shoulder_right, sleeve_right_top, sleeve_right_bottom, armpit_right]
profile: {thickness_m: 0.05, width_m: 0.09}
