/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

Description
    The fluid force models against their formulas written out by hand from
    the papers (not from the models' code): Di Felice (1994) drag with C_d
    and chi as published (the model uses an algebraically rearranged form),
    the pressure-gradient, viscous and Archimedes forces of
    CFDEMcoupling-PUBLIC 3.8.1; which part of the force (explicit or drag
    coefficient) each model fills and that it adds to what is there; which
    reactions go to the fluid (model A); and that the selector's error for
    an unknown name names the entry, the name, the valid names, the file
    and the entry's line.

\*---------------------------------------------------------------------------*/

#include "fluidForceModel.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "mathematicalConstants.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// Water at 20 C (rho, nu: CRC Handbook, 97th ed., 6-6) and standard gravity
// (CGPM 1901, 9.80665 m/s2), pointing down -z
const fluidForceModel::fluidProperties water{998.2, 1.004e-6, {0, 0, -9.80665}};

// A D50 grain of the EFA specimens (paper: D50 = 0.77 mm) moving slowly
const fluidForceModel::grain grain{7.7e-4, {0.01, -0.002, 0.003}};

// The fluid at the grain: flow of about the EFA's near-bed velocity, a bed's
// void fraction, a pressure gradient and a stress divergence of the order
// of the Ergun bed's (tests/cases/ergunPackedBed: about 2 kPa/m)
const fluidForceModel::fluidAtGrain fluidAtGrain
{
    {0.12, 0.01, -0.03},    // U [m/s]
    0.45,                   // alpha [-]
    {150, -40, 2000},       // grad p [Pa/m]
    {-3, 7, 11}             // div tau [N/m3]
};

// Results are compared to the hand formulas to round-off: 1e-12 relative
// (each side is some twenty floating-point operations, 1e-16 each; an error
// in a formula changes the force by far more)
const scalar roundOff = 1e-12;

const scalar pi = constant::mathematical::pi;

// The project's force models, by their words in forceModels
const wordList allForces
{
    "diFeliceDrag",
    "pressureGradient",
    "viscousForce",
    "archimedesBuoyancy"
};

autoPtr<fluidForceModel> select(const word& name, const string& coupling = "")
{
    IStringStream is(coupling);
    const dictionary dict(is);
    return fluidForceModel::New(name, dict, water);
}

// The force a model adds to nothing: explicit part F_e and drag coefficient K
struct added
{
    vector explicitForce;
    scalar dragCoeff;
};

added add
(
    const fluidForceModel& model,
    const fluidForceModel::grain& p = grain,
    const fluidForceModel::fluidAtGrain& f = fluidAtGrain
)
{
    added result{Zero, 0};
    model.add(p, f, result.explicitForce, result.dragCoeff);
    return result;
}

std::string str(const vector& v)
{
    OStringStream os;
    os.precision(17);
    os  << v;
    return os.str();
}

void expectNear(const vector& a, const vector& b, const scalar relTol)
{
    EXPECT_LE(mag(a - b), relTol*mag(b)) << str(a) << " vs " << str(b);
}

// Di Felice (1994) as published, at the clamped alpha: the force vector
vector diFeliceForce
(
    const fluidForceModel::grain& p,
    const fluidForceModel::fluidAtGrain& f,
    const scalar alphaMin
)
{
    const scalar alpha = std::min(std::max(f.alpha, alphaMin), 1.0);
    const vector Ur = f.U - p.v;
    const scalar Re = alpha*p.d*mag(Ur)/water.nu;
    const scalar Cd = std::pow(0.63 + 4.8/std::sqrt(Re), 2);
    const scalar chi =
        3.7 - 0.65*std::exp(-std::pow(1.5 - std::log10(Re), 2)/2);
    return
        0.5*Cd*water.rho*(pi*p.d*p.d/4)*mag(Ur)*Ur*std::pow(alpha, 2 - chi);
}

}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(fluidForceModels, pressureGradient)
{
    const added F = add(select("pressureGradient"));

    // F = -V_p grad p
    const scalar Vp = pi*std::pow(grain.d, 3)/6;
    expectNear(F.explicitForce, -Vp*fluidAtGrain.gradP, roundOff);
    EXPECT_EQ(F.dragCoeff, 0);
}


TEST(fluidForceModels, viscousForce)
{
    const added F = add(select("viscousForce"));

    // F = V_p div(tau)
    const scalar Vp = pi*std::pow(grain.d, 3)/6;
    expectNear(F.explicitForce, Vp*fluidAtGrain.divTau, roundOff);
    EXPECT_EQ(F.dragCoeff, 0);
}


TEST(fluidForceModels, archimedesBuoyancy)
{
    const added F = add(select("archimedesBuoyancy"));

    // The weight of the displaced water, upwards: rho g pi d^3/6
    // = 998.2 kg/m3 9.80665 m/s2 2.3904e-10 m3 = 2.3400e-6 N (by hand, to
    // the 5 digits the tolerance allows)
    EXPECT_NEAR(F.explicitForce.z(), 2.3400e-6, 0.0001e-6);
    expectNear
    (
        F.explicitForce,
        -water.rho*(pi*std::pow(grain.d, 3)/6)*water.g,
        roundOff
    );
    EXPECT_EQ(F.dragCoeff, 0);
}


TEST(fluidForceModels, diFeliceDragAsPublished)
{
    const autoPtr<fluidForceModel> model(select("diFeliceDrag"));

    // At a bed's alpha, at alpha = 1 (chi's factor is 1), and below the
    // clamp (0.3 by default: alpha = 0.1 gives the force at 0.3)
    for (const scalar alpha : {0.45, 1.0, 0.1})
    {
        fluidForceModel::fluidAtGrain f = fluidAtGrain;
        f.alpha = alpha;

        const added F = add(model(), grain, f);

        EXPECT_EQ(F.explicitForce, vector::zero);
        expectNear
        (
            F.dragCoeff*(f.U - grain.v),
            diFeliceForce(grain, f, 0.3),
            roundOff
        );
    }
}


TEST(fluidForceModels, diFeliceDragAlphaMin)
{
    const autoPtr<fluidForceModel> model
    (
        select("diFeliceDrag", "diFeliceDragCoeffs { alphaMin 0.2; }")
    );

    fluidForceModel::fluidAtGrain f = fluidAtGrain;
    f.alpha = 0.1;
    const added F = add(model(), grain, f);
    expectNear
    (
        F.dragCoeff*(f.U - grain.v),
        diFeliceForce(grain, f, 0.2),
        roundOff
    );

    // alphaMin outside (0, 1] is refused
    EXPECT_THROW
    (
        select("diFeliceDrag", "diFeliceDragCoeffs { alphaMin 0; }"),
        Foam::error
    );
}


TEST(fluidForceModels, diFeliceDragStokesLimit)
{
    // As U_r -> 0, C_d |U_r| -> 4.8^2 nu/(d alpha) and chi -> 3.7:
    // K = 1/2 rho pi d^2/4 4.8^2 nu/(d alpha) alpha^(2 - 3.7), finite
    fluidForceModel::fluidAtGrain f = fluidAtGrain;
    f.U = grain.v;
    const added F = add(select("diFeliceDrag"), grain, f);

    const scalar alpha = f.alpha;
    const scalar K =
        0.5*water.rho*(pi*grain.d*grain.d/4)
       *sqr(4.8)*water.nu/(grain.d*alpha)*std::pow(alpha, 2 - 3.7);
    EXPECT_NEAR(F.dragCoeff, K, roundOff*K);
}


TEST(fluidForceModels, addToWhatIsThere)
{
    // Each model adds to the sums over the models, leaving the other part
    // as it is
    for (const word& name : allForces)
    {
        const autoPtr<fluidForceModel> model(select(name));
        const added alone = add(model());

        const vector F0(1e-6, -2e-6, 3e-6);
        const scalar K0 = 4e-5;
        vector explicitForce = F0;
        scalar dragCoeff = K0;
        model->add(grain, fluidAtGrain, explicitForce, dragCoeff);

        expectNear(explicitForce, F0 + alone.explicitForce, roundOff);
        EXPECT_NEAR(dragCoeff, K0 + alone.dragCoeff, roundOff*dragCoeff)
            << name;
    }
}


TEST(fluidForceModels, exchangedWithFluid)
{
    // Model A (Zhou et al. 2010, Table 1): only the drag's reaction is in
    // the fluid's exchange term
    EXPECT_TRUE(select("diFeliceDrag")->exchangedWithFluid());
    EXPECT_FALSE(select("pressureGradient")->exchangedWithFluid());
    EXPECT_FALSE(select("viscousForce")->exchangedWithFluid());
    EXPECT_FALSE(select("archimedesBuoyancy")->exchangedWithFluid());
}


TEST(fluidForceModels, typeIsTheDictionaryWord)
{
    for (const word& name : allForces)
    {
        EXPECT_EQ(select(name)->type(), name);
    }
}


TEST(fluidForceModels, unknownNameIsFatalIOError)
{
    // The entry on line 3 of the coupling dictionary
    IStringStream is
    (
        "voidFractionModel divided;\n"
        "frozenUntil 0;\n"
        "forceModels (diFeliceDrag pressureGradientForce);\n"
    );
    dictionary dict(is);
    dict.name() = "constant/demCloudProperties.coupling";

    try
    {
        fluidForceModel::New("pressureGradientForce", dict, water);
        ADD_FAILURE() << "no error for an unknown force model";
    }
    catch (const Foam::IOerror& err)
    {
        const std::string msg(err.message());
        for
        (
            const char* part
          : {
                "Unknown forceModels type pressureGradientForce",
                "entry 'forceModels'",
                "Valid forceModels types"
            }
        )
        {
            EXPECT_NE(msg.find(part), std::string::npos)
                << "'" << part << "' not in: " << msg;
        }

        // The valid names, as words of the list after "Valid"
        const std::string valid(msg.substr(msg.find("Valid")));
        for
        (
            const char* name
          : {
                "archimedesBuoyancy",
                "diFeliceDrag",
                "pressureGradient",
                "viscousForce"
            }
        )
        {
            const std::size_t at = valid.find(name);
            ASSERT_NE(at, std::string::npos) << name << " not in: " << valid;
            const char next = valid[at + std::string(name).size()];
            EXPECT_TRUE(next == ' ' || next == ')' || next == '\n')
                << name << " not a whole word in: " << valid;
        }
        EXPECT_EQ(err.ioFileName(), "constant/demCloudProperties.coupling");
        // The entry's line, not the dictionary's first: IStringStream
        // counts lines from 0 (IFstream, for a case's files, from 1), so
        // the third line is 2
        EXPECT_EQ(err.ioStartLineNumber(), 2);
    }
}


// ************************************************************************* //
