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
    neighbourList::needRebuild (four grains at a time where the processor
    has AVX2, the rest one by one) against its definition computed here:
    a grain has moved more than skin/2 since the build, |x - x0|^2 >
    (skin/2)^2 with |.|^2 as Foam::magSqr. 83 grains (20 blocks of four in
    two chunks, and 3 left over): every grain moved alone along every
    component, just below, at and just above skin/2, both ways; then
    random displacements whose |x - x0|^2 is within a few units in the last
    place of the limit, where the order of the sums decides.

\*---------------------------------------------------------------------------*/

#include "neighbourListTestMaterials.H"

#undef Log
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

//- The definition: has a grain moved more than skin/2 since x0?
bool movedFar(const UList<vector>& x, const UList<vector>& x0, scalar skin)
{
    const scalar lim = sqr(0.5*skin);
    forAll(x, i)
    {
        if (magSqr(x[i] - x0[i]) > lim)
        {
            return true;
        }
    }
    return false;
}

} // End anonymous namespace


// Shown to fail: with the four-grain test's sums in another order
// (d_x^2 + (d_y^2 + d_z^2): near-limit trial 9), with the one-by-one loop
// starting one grain late (grain 80's move missed), and with the y and z
// lanes swapped in the sort of the squares (the single moves still pass;
// near-limit trial 59).
// Running time: < 0.1 s.
TEST(neighbourList, needRebuildAsItsDefinition)
{
    const label n = 83;
    const scalar skin = 1e-4;
    const scalar h = 0.5*skin;
    testClouds::randomBedList bed(17, n, skin);
    const neighbourList& list = bed.list;
    const demWalls& walls = bed.walls;
    const List<vector>& x0 = bed.x;
    Random& rnd = bed.rnd;
    EXPECT_FALSE(list.needRebuild(x0, walls, skin));

    // One grain moved along one component: 0.999999 h, h, 1.000001 h
    label nChecked = 0;
    label nTrue = 0;
    for (label g = 0; g < n; ++g)
    {
        for (direction c = 0; c < 3; ++c)
        {
            for
            (
                const scalar f
              : {-1.000001, -1.0, -0.999999, 0.999999, 1.0, 1.000001}
            )
            {
                List<vector> x(x0);
                x[g][c] += f*h;
                const bool expected = movedFar(x, x0, skin);
                ASSERT_EQ(list.needRebuild(x, walls, skin), expected)
                    << "grain " << g << " moved " << f << " skin/2 along "
                    << label(c);
                ++nChecked;
                nTrue += expected;
            }
        }
    }
    // The far moves are found, the near ones are not
    EXPECT_GE(nTrue, 2*3*n);
    EXPECT_LE(nTrue, 4*3*n);

    // Random directions scaled to |d| = h (1 + k 2^-52), k = -8..8, one to
    // three grains moved: the sums' last bits decide
    label nNearTrue = 0;
    label nNearFalse = 0;
    for (label trial = 0; trial < 4000; ++trial)
    {
        List<vector> x(x0);
        const label nMoved = 1 + trial % 3;
        for (label m = 0; m < nMoved; ++m)
        {
            const label g = min(label(rnd.sample01<scalar>()*n), n - 1);
            vector e
            (
                2*rnd.sample01<scalar>() - 1,
                2*rnd.sample01<scalar>() - 1,
                2*rnd.sample01<scalar>() - 1
            );
            e /= mag(e) + VSMALL;
            const label k = label(17*rnd.sample01<scalar>()) - 8;
            x[g] = x0[g] + (h*(1 + k*pow(2.0, -52)))*e;
        }
        const bool expected = movedFar(x, x0, skin);
        ASSERT_EQ(list.needRebuild(x, walls, skin), expected)
            << "near-limit trial " << trial;
        (expected ? nNearTrue : nNearFalse) += 1;
    }
    // Both outcomes occur (the cases are at the limit)
    EXPECT_GT(nNearTrue, 400);
    EXPECT_GT(nNearFalse, 400);
    Info<< "needRebuild: " << nChecked << " single moves, near the limit "
        << nNearTrue << " far and " << nNearFalse << " not" << endl;
}


// ************************************************************************* //
