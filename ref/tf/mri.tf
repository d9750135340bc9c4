# MRI (T1 head): background transparent, tissue from warm red to white.
# value  r   g   b   alpha
0        0   0   0   0
25       0   0   0   0
60       170 80  60  8
120      230 180 140 50
255      255 255 255 160
