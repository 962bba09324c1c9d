void f() {}
#version 450 core
