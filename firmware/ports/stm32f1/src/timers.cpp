// TIM2 encoder, TIM3 H-bridge PWM and servo PWM; see timers.hpp.
#include "timers.hpp"

#include <cmath>

#include "clock.hpp"
#include "coopnav/firmware/core/servo_mapping.hpp"
#include "registers.hpp"

namespace coopnav::stm32f1 {
namespace {

constexpr unsigned kPinEncoderA = 0;     // PA0 TIM2_CH1
constexpr unsigned kPinEncoderB = 1;     // PA1 TIM2_CH2
constexpr unsigned kPinPwm1 = 6;         // PA6 TIM3_CH1
constexpr unsigned kPinPwm2 = 7;         // PA7 TIM3_CH2
constexpr unsigned kPinBridgeFault = 0;  // PB0, active low

constexpr std::uint32_t kMotorArr = kApb1TimerHz / Tim3HBridge::kPwmHz - 1;  // 3599
// Servos: 72 MHz / 24 = 3 MHz counter, 60000 counts = 20 ms.
constexpr std::uint32_t kServoPsc = 23;
constexpr std::uint32_t kServoCounterHz = kApb1TimerHz / (kServoPsc + 1);
constexpr std::uint32_t kServoArr = kServoCounterHz / 50 - 1;
static_assert(kServoArr + 1 == 60000, "servo frame = 20 ms");

void pwm_channels_init(std::uint32_t psc, std::uint32_t arr) noexcept {
  RCC().APB2ENR |= RCC_APB2ENR_IOPAEN;
  RCC().APB1ENR |= RCC_APB1ENR_TIM3EN;
  gpio_configure(GPIOA(), kPinPwm1, GPIO_AF_PUSH_PULL_50MHZ);
  gpio_configure(GPIOA(), kPinPwm2, GPIO_AF_PUSH_PULL_50MHZ);
  Tim& tim = TIM3();
  tim.CR1 = 0;
  tim.PSC = psc;
  tim.ARR = arr;
  tim.CCR1 = 0;
  tim.CCR2 = 0;
  tim.CCMR1 = TIM_CCMR1_OC1M_PWM1 | TIM_CCMR1_OC1PE | TIM_CCMR1_OC2M_PWM1 | TIM_CCMR1_OC2PE;
  tim.CCER = TIM_CCER_CC1E | TIM_CCER_CC2E;
  tim.EGR = TIM_EGR_UG;  // load PSC/ARR and the preloads
  tim.CR1 = TIM_CR1_ARPE | TIM_CR1_CEN;
}

}  // namespace

void Tim2Encoder::init() noexcept {
  RCC().APB2ENR |= RCC_APB2ENR_IOPAEN;
  RCC().APB1ENR |= RCC_APB1ENR_TIM2EN;
  gpio_configure(GPIOA(), kPinEncoderA, GPIO_INPUT_FLOATING);
  gpio_configure(GPIOA(), kPinEncoderB, GPIO_INPUT_FLOATING);
  Tim& tim = TIM2();
  tim.CR1 = 0;
  tim.CCMR1 = TIM_CCMR1_CC1S_TI1 | TIM_CCMR1_IC1F_N8 | TIM_CCMR1_CC2S_TI2 | TIM_CCMR1_IC2F_N8;
  tim.CCER = 0;  // both inputs non-inverted
  tim.SMCR = TIM_SMCR_SMS_ENCODER3;
  tim.ARR = 0xFFFFu;
  tim.CNT = 0;
  tim.CR1 = TIM_CR1_CEN;
}

std::uint16_t Tim2Encoder::count() const noexcept { return static_cast<std::uint16_t>(TIM2().CNT); }

void Tim3HBridge::init() noexcept {
  pwm_channels_init(0, kMotorArr);
  RCC().APB2ENR |= RCC_APB2ENR_IOPBEN;
  gpio_configure(GPIOB(), kPinBridgeFault, GPIO_INPUT_PULL);
  GPIOB().BSRR = 1u << kPinBridgeFault;  // pull-up: open-drain nFAULT
}

void Tim3HBridge::set_duty(float duty) noexcept {
  if (std::isnan(duty)) duty = 0.0F;
  const float magnitude = duty < 0.0F ? -duty : duty;
  const float clamped = magnitude > 1.0F ? 1.0F : magnitude;
  const auto compare = static_cast<std::uint32_t>(clamped * static_cast<float>(kMotorArr + 1) + 0.5F);
  Tim& tim = TIM3();
  if (duty >= 0.0F) {
    tim.CCR2 = 0;
    tim.CCR1 = compare;
  } else {
    tim.CCR1 = 0;
    tim.CCR2 = compare;
  }
}

void Tim3HBridge::brake() noexcept {
  TIM3().CCR1 = kMotorArr + 1;  // 100 %: both inputs high
  TIM3().CCR2 = kMotorArr + 1;
}

void Tim3HBridge::coast() noexcept {
  TIM3().CCR1 = 0;
  TIM3().CCR2 = 0;
}

bool Tim3HBridge::over_current() const noexcept { return (GPIOB().IDR & (1u << kPinBridgeFault)) == 0; }

void Tim3Servos::init() noexcept { pwm_channels_init(kServoPsc, kServoArr); }

void Tim3Servos::set_pulse_ns(std::size_t channel, std::uint32_t pulse_ns) noexcept {
  if (pulse_ns < firmware::kServoPulseMinNs) pulse_ns = firmware::kServoPulseMinNs;
  if (pulse_ns > firmware::kServoPulseMaxNs) pulse_ns = firmware::kServoPulseMaxNs;
  // counts = pulse · 3 MHz = pulse_ns · 3 / 1000, rounded.
  const std::uint32_t counts = (pulse_ns * 3u + 500u) / 1000u;
  if (channel == 0) TIM3().CCR1 = counts;
  if (channel == 1) TIM3().CCR2 = counts;
}

void Tim3Servos::disable(std::size_t channel) noexcept {
  if (channel == 0) TIM3().CCR1 = 0;  // line low: no pulses
  if (channel == 1) TIM3().CCR2 = 0;
}

}  // namespace coopnav::stm32f1
