# colours near the largest double: the image would be NaN
0 1e308 1e308 1e308 1
1 1e308 1e308 1e308 2
