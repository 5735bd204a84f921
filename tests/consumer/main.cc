// Links the installed isolator, loads the bundled parameters, feeds one related
// action with a persistent "unrecognised" vision symptom (6 s at 10 Hz: with the
// calibrated evidence weight, about three runs' worth of evidence) and expects
// Vision(box) to be isolated. Exit 0 on success.
#include <cstdio>

#include "faultline/isolation/isolator.h"
#include "faultline/isolation/params_yaml.h"

int main(int argc, char** argv) {
  namespace fi = faultline::isolation;
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer PARAMS.yaml\n");
    return 2;
  }
  const fi::IsolatorModel model(fi::LoadParamsFile(argv[1]), {"box"});
  fi::IsolatorState state(model);
  const int args[] = {0};
  fi::BeginAction(model, 0, "move-to-obj", args, 0.0, &state);
  fi::Expectation expect;
  expect.objects.push_back({0, Eigen::Vector3d(1.0, 0.0, 0.025), true, true});
  fi::Observation obs;
  obs.segments.push_back({Eigen::Vector3d(1.0, 0.01, 0.025), Eigen::Vector3d::Constant(0.05), 300, {}, {}});
  for (int t = 0; t < 60; ++t) {
    obs.time_s = 0.1 * t;
    fi::Update(model, obs, expect, &state);
  }
  fi::EndAction(model, 6.0, &state);
  const fi::IsolationResult r = fi::Isolate(model, state, fi::VerticalMode::kExact);
  if (r.candidates.empty() || r.candidates.front().name != "Vision(box)") {
    std::fprintf(stderr, "consumer: expected Vision(box) to be isolated\n");
    return 1;
  }
  std::printf("consumer: %s isolated with P = %.3f\n", r.candidates.front().name.c_str(),
              r.candidates.front().probability);
  return 0;
}
