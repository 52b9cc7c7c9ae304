#pragma once
// Pointwise activations (the slopes the reference uses: LeakyReLU 0.2, method-reference §2).
// Each backward takes the tensor the forward read (input, or output for tanh).
#include "core/nn/tensor.h"

namespace meshinv::nn {

inline constexpr float kLeakyReluSlope = 0.2f;  // method-reference §2.1, §2.2, §2.3

// y = x for x > 0, slope·x otherwise. In place is allowed (&x == &y).
void leaky_relu(const Tensor& x, float slope, Tensor& y);
// dx = dy where x > 0, slope·dy otherwise (x: the forward input; &dy == &dx allowed).
void leaky_relu_backward(const Tensor& x, const Tensor& dy, float slope, Tensor& dx);

void relu(const Tensor& x, Tensor& y);
void relu_backward(const Tensor& x, const Tensor& dy, Tensor& dx);

void tanh(const Tensor& x, Tensor& y);
// dx = dy·(1 − y²), y: the forward output.
void tanh_backward(const Tensor& y, const Tensor& dy, Tensor& dx);

// y = 1 / (1 + e^−x) (IS-Net's output); in place is allowed.
void sigmoid(const Tensor& x, Tensor& y);
// dx = dy·y·(1 − y), y: the forward output.
void sigmoid_backward(const Tensor& y, const Tensor& dy, Tensor& dx);

}  // namespace meshinv::nn
