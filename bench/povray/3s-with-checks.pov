// translated from 3s-with-checks.rts by rts2pov.py
global_settings { assumed_gamma 1.0 max_trace_level 5 ambient_light rgb 0.7 }
camera { perspective location <-10, 75, 60> look_at <-9, 67.5, 54> right -x up y angle 60 }
light_source { <-30, 10, 60> color rgb 0.5  }
light_source { <0, 10, 60> color rgb 0.5  }
light_source { <30, 10, 60> color rgb 0.5  }
light_source { <-30, 1, -25> color rgb 0.7  }
light_source { <5, 1, -25> color rgb 0.7  }
light_source { <40, 1, -25> color rgb 0.7  }
background { rgb 0 }
sphere { <-25, 10, 0>, 10 texture { pigment { rgb <0.4, 0, 0> } finish { ambient rgb <1.5, 0, 0> diffuse 1 specular 0.4 roughness 0.0078125 reflection { rgb <0.4, 0.4, 0.4> } } } }
sphere { <0, 10, 0>, 10 texture { pigment { rgb <0, 0.4, 0> } finish { ambient rgb <0, 1.5, 0> diffuse 1 specular 0.4 roughness 0.0078125 reflection { rgb <0.4, 0.4, 0.4> } } } }
sphere { <25, 10, 0>, 10 texture { pigment { rgb <0, 0, 0.4> } finish { ambient rgb <0, 0, 1.5> diffuse 1 specular 0.4 roughness 0.0078125 reflection { rgb <0.4, 0.4, 0.4> } } } }
plane { <0, 1, 0>, 0 texture { pigment { rgb <0.5, 0.5, 0.5> } finish { ambient rgb <1.6, 1.6, 1.6> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-150, 0.001, -150>, <-150, 0.001, -120>, <-120, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, -120>, <-120, 0.001, -150>, <-150, 0.001, -150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, -150>, <-90, 0.001, -120>, <-60, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, -120>, <-60, 0.001, -150>, <-90, 0.001, -150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, -150>, <-30, 0.001, -120>, <0, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, -120>, <0, 0.001, -150>, <-30, 0.001, -150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, -150>, <30, 0.001, -120>, <60, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, -120>, <60, 0.001, -150>, <30, 0.001, -150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, -150>, <90, 0.001, -120>, <120, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, -120>, <120, 0.001, -150>, <90, 0.001, -150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, -120>, <-120, 0.001, -90>, <-90, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, -90>, <-90, 0.001, -120>, <-120, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, -120>, <-60, 0.001, -90>, <-30, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, -90>, <-30, 0.001, -120>, <-60, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, -120>, <0, 0.001, -90>, <30, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, -90>, <30, 0.001, -120>, <0, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, -120>, <60, 0.001, -90>, <90, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, -90>, <90, 0.001, -120>, <60, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, -120>, <120, 0.001, -90>, <150, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <150, 0.001, -90>, <150, 0.001, -120>, <120, 0.001, -120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-150, 0.001, -90>, <-150, 0.001, -60>, <-120, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, -60>, <-120, 0.001, -90>, <-150, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, -90>, <-90, 0.001, -60>, <-60, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, -60>, <-60, 0.001, -90>, <-90, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, -90>, <-30, 0.001, -60>, <0, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, -60>, <0, 0.001, -90>, <-30, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, -90>, <30, 0.001, -60>, <60, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, -60>, <60, 0.001, -90>, <30, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, -90>, <90, 0.001, -60>, <120, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, -60>, <120, 0.001, -90>, <90, 0.001, -90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, -60>, <-120, 0.001, -30>, <-90, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, -30>, <-90, 0.001, -60>, <-120, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, -60>, <-60, 0.001, -30>, <-30, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, -30>, <-30, 0.001, -60>, <-60, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, -60>, <0, 0.001, -30>, <30, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, -30>, <30, 0.001, -60>, <0, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, -60>, <60, 0.001, -30>, <90, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, -30>, <90, 0.001, -60>, <60, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, -60>, <120, 0.001, -30>, <150, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <150, 0.001, -30>, <150, 0.001, -60>, <120, 0.001, -60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-150, 0.001, -30>, <-150, 0.001, 0>, <-120, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, 0>, <-120, 0.001, -30>, <-150, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, -30>, <-90, 0.001, 0>, <-60, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, 0>, <-60, 0.001, -30>, <-90, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, -30>, <-30, 0.001, 0>, <0, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, 0>, <0, 0.001, -30>, <-30, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, -30>, <30, 0.001, 0>, <60, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, 0>, <60, 0.001, -30>, <30, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, -30>, <90, 0.001, 0>, <120, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, 0>, <120, 0.001, -30>, <90, 0.001, -30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, 0>, <-120, 0.001, 30>, <-90, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, 30>, <-90, 0.001, 0>, <-120, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, 0>, <-60, 0.001, 30>, <-30, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, 30>, <-30, 0.001, 0>, <-60, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, 0>, <0, 0.001, 30>, <30, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, 30>, <30, 0.001, 0>, <0, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, 0>, <60, 0.001, 30>, <90, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, 30>, <90, 0.001, 0>, <60, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, 0>, <120, 0.001, 30>, <150, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <150, 0.001, 30>, <150, 0.001, 0>, <120, 0.001, 0> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-150, 0.001, 30>, <-150, 0.001, 60>, <-120, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, 60>, <-120, 0.001, 30>, <-150, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, 30>, <-90, 0.001, 60>, <-60, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, 60>, <-60, 0.001, 30>, <-90, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, 30>, <-30, 0.001, 60>, <0, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, 60>, <0, 0.001, 30>, <-30, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, 30>, <30, 0.001, 60>, <60, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, 60>, <60, 0.001, 30>, <30, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, 30>, <90, 0.001, 60>, <120, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, 60>, <120, 0.001, 30>, <90, 0.001, 30> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, 60>, <-120, 0.001, 90>, <-90, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, 90>, <-90, 0.001, 60>, <-120, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, 60>, <-60, 0.001, 90>, <-30, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, 90>, <-30, 0.001, 60>, <-60, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, 60>, <0, 0.001, 90>, <30, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, 90>, <30, 0.001, 60>, <0, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, 60>, <60, 0.001, 90>, <90, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, 90>, <90, 0.001, 60>, <60, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, 60>, <120, 0.001, 90>, <150, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <150, 0.001, 90>, <150, 0.001, 60>, <120, 0.001, 60> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-150, 0.001, 90>, <-150, 0.001, 120>, <-120, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, 120>, <-120, 0.001, 90>, <-150, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, 90>, <-90, 0.001, 120>, <-60, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, 120>, <-60, 0.001, 90>, <-90, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, 90>, <-30, 0.001, 120>, <0, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, 120>, <0, 0.001, 90>, <-30, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, 90>, <30, 0.001, 120>, <60, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, 120>, <60, 0.001, 90>, <30, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, 90>, <90, 0.001, 120>, <120, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, 120>, <120, 0.001, 90>, <90, 0.001, 90> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-120, 0.001, 120>, <-120, 0.001, 150>, <-90, 0.001, 150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-90, 0.001, 150>, <-90, 0.001, 120>, <-120, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-60, 0.001, 120>, <-60, 0.001, 150>, <-30, 0.001, 150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <-30, 0.001, 150>, <-30, 0.001, 120>, <-60, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <0, 0.001, 120>, <0, 0.001, 150>, <30, 0.001, 150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <30, 0.001, 150>, <30, 0.001, 120>, <0, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <60, 0.001, 120>, <60, 0.001, 150>, <90, 0.001, 150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <90, 0.001, 150>, <90, 0.001, 120>, <60, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <120, 0.001, 120>, <120, 0.001, 150>, <150, 0.001, 150> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
triangle { <150, 0.001, 150>, <150, 0.001, 120>, <120, 0.001, 120> texture { pigment { rgb <0, 0, 0> } finish { ambient rgb <0, 0, 0> diffuse 1 specular 0.1 roughness 1 reflection { rgb <0.1, 0.1, 0.1> } } } }
