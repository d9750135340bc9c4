# CT bone: air and soft tissue transparent, bone ivory and nearly opaque.
# value  r   g   b   alpha
0        0   0   0   0
90       0   0   0   0
110      180 90  60  6
140      230 190 150 60
200      250 240 220 180
255      255 255 250 230
