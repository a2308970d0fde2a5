import { describe, expect, it } from "vitest";
import { fixed, meanSd, signed, significant } from "./numbers";

describe("significant", () => {
  it("writes significant digits, an exponent only when tiny or huge", () => {
    expect(significant(0.000446601945, 6)).toBe("4.46602e-4");
    expect(significant(-5.573352317, 6)).toBe("-5.57335");
    expect(significant(11635.5067, 6)).toBe("11635.5");
    expect(significant(1234567, 4)).toBe("1.235e+6");
    expect(significant(-12.3456, 4)).toBe("-12.35");
    expect(significant(0, 4)).toBe("0");
    expect(significant(-0, 4)).toBe("0");
    expect(significant(0.000438, 5, { small: 0 })).toBe("0.000438");
    expect(significant(123456, 5, { large: 1e5 })).toBe("1.2346e+5");
  });
  it("says a missing value is missing", () => {
    expect(significant(null, 4)).toBe("—");
    expect(significant(Number.NaN, 4)).toBe("—");
    expect(significant(undefined, 4, { missing: "" })).toBe("");
  });
});

describe("fixed", () => {
  it("writes the decimals it is given, a count as a whole number", () => {
    expect(fixed(0.8976, 2)).toBe("0.90");
    expect(fixed(51.72, 1)).toBe("51.7");
    expect(fixed(1.14449, 3)).toBe("1.144");
    expect(fixed(268.482, 1)).toBe("268.5");
    expect(fixed(88, 0)).toBe("88");
    expect(fixed(0.5, 2)).toBe("0.50");
  });
  it("never writes -0 nor NaN", () => {
    expect(fixed(-0.001, 2)).toBe("0.00");
    expect(fixed(-0.04, 1)).toBe("0.0");
    expect(fixed(-0.4, 0)).toBe("0");
    expect(fixed(null, 2)).toBe("—");
    expect(fixed(Number.NaN, 3)).toBe("—");
    expect(fixed("1.2", 1)).toBe("—");
  });
  it("writes significant digits where the decimals differ per row (null)", () => {
    expect(fixed(1.23456, null)).toBe("1.235");
  });
});

describe("meanSd and signed", () => {
  it("write mean and SD with the same decimals", () => {
    expect(meanSd(1.0943, 0.0312, 3)).toBe("1.094 ± 0.031");
    expect(meanSd(0.8986, 0.0204, 2)).toBe("0.90 ± 0.02");
    expect(meanSd(1.2, null, 3)).toBe("1.200");
    expect(meanSd(null, 0.1, 3)).toBe("—");
    expect(meanSd(-0.01, 0.02, 1)).toBe("0.0 ± 0.0");
  });
  it("sign a value, never -0.0", () => {
    expect(signed(-0.04, 1)).toBe("0.0");
    expect(signed(2.71, 1)).toBe("+2.7");
    expect(signed(-1.25, 1)).toBe("-1.3");
    expect(signed(null, 1)).toBe("—");
  });
});
